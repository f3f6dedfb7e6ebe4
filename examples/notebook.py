"""Solve a UAM through three triangles, sample it, and draw the vertex trails to a PNG.

Run after the build (the module is in build/python):
    PYTHONPATH=build/python /usr/bin/python3 examples/notebook.py [OUT.png]
Debian's /usr/bin/python3 has python3-numpy and python3-matplotlib.
"""

import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import uam

# Three poses of a triangle: its D+1 = 3 points, one per row.
p0 = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
pm = np.array([[1.5, 0.8], [2.2, 1.5], [0.9, 1.6]])
p1 = np.array([[3.0, 0.0], [3.0, 1.2], [2.1, 0.2]])
poses = np.array([p0, pm, p1])

times = np.linspace(0.0, 1.0, 200)
figure, axes = plt.subplots(figsize=(7, 4))
for method, colour in (("uam-mid", "tab:blue"), ("bisam", "tab:orange"), ("polar", "tab:green")):
    if method == "polar":
        motion = uam.solve(method, poses[[0, 2]])  # two poses: it cannot pass through Pm
    else:
        motion = uam.solve(method, poses)
    trails = motion.vertices(times)  # (200, 3 points, 2 coordinates)
    for point in range(3):
        axes.plot(trails[:, point, 0], trails[:, point, 1], color=colour, lw=1,
                  label=method if point == 0 else None)
for pose in poses:
    axes.fill(pose[:, 0], pose[:, 1], facecolor="none", edgecolor="black")

motion = uam.solve("uam-mid", poses)
k = motion.K
axes.set_title(f"trails through P0, Pm, P1; uam-mid's constant K = A^-1 A'' has trace "
               f"{np.trace(k):.3f}")
axes.set_aspect("equal")
axes.legend(loc="lower left")
out = sys.argv[1] if len(sys.argv) > 1 else "notebook.png"
figure.savefig(out, dpi=120, bbox_inches="tight")
print(f"uam {uam.__version__}: wrote {out}")
