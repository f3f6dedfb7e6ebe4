#!/usr/bin/env python3
"""Random `uam eval` lines of every method, for checking that a change leaves answers as they
were: `python3 scripts/random-eval-lines.py 10000 1 | build/uam eval | sha256sum` before and
after. Poses are uniform in [-2, 2]^D (world coordinates, general position); 2D and 3D
alternate; a fifth of the uam-mid lines and a third of the uam-spline lines have key times, one
in fifty uam-rest and uam-mid lines asks for every branch, one in seven closed-form lines takes
the matfun solver. Comparison motions are sampled on [0, 1], the others on [-0.5, 1.5].
Usage: scripts/random-eval-lines.py [LINES_PER_METHOD] [SEED]
"""
import json
import random
import sys

POSES = {"sam": 2, "uam-rest": 2, "uam-mid": 3, "lerp": 2, "polar": 2, "alexa": 2, "bisam": 3,
         "polysam": 4, "polysam-four-point": 5, "polyuam": 5, "uam-spline": 5}
CLOSED = ("sam", "uam-rest", "uam-mid")


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 1)

    def pose(d):
        return [[rng.uniform(-2, 2) for _ in range(d)] for _ in range(d + 1)]

    for method, count in POSES.items():
        for i in range(n):
            d = 2 + i % 2
            line = {"id": f"{method}-{i}", "method": method,
                    "poses": [pose(d) for _ in range(count)]}
            unit = method not in CLOSED + ("uam-spline",)
            line["times"] = [rng.uniform(0, 1) if unit else rng.uniform(-0.5, 1.5)
                             for _ in range(3)]
            if method == "uam-mid" and i % 5 == 1:
                line["key_times"] = [0, rng.uniform(0.1, 0.9), 1]
            if method == "uam-spline" and i % 3 == 1:
                line["key_times"] = sorted(rng.uniform(0, 1) for _ in range(count))
            if method in ("uam-rest", "uam-mid") and i % 50 == 7:
                line["branches"] = "all"
            if method in CLOSED and i % 7 == 3:
                line["solver"] = "matfun"
                line.pop("branches", None)
                line.pop("key_times", None)
            print(json.dumps(line))


if __name__ == "__main__":
    main()
