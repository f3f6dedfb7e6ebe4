"""Run by Blender (blender -b --factory-startup --python blender-probe.py -- FILE.glb FPS
FRAME...): imports the .glb with Blender's own glTF importer at the file's frame rate, and
prints, after "uam-probe:", the world vertices of the mesh that is not "poses" at each frame
(Blender's coordinates: the importer turns glTF's +Y up into Blender's +Z up), the object
names and the animation's frame range, as JSON (tests/animate/test_animate.py)."""
import json
import sys

import numpy

# Debian's Blender 3.4 importer calls numpy.bool, which Debian's numpy 1.24 no longer has (the
# alias was deprecated in 1.20 and removed in 1.24; the builtin is what it meant).
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402 (after the alias it needs)

args = sys.argv[sys.argv.index("--") + 1:]
path, fps, frames = args[0], float(args[1]), [int(f) for f in args[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))  # keyframe k at k / fps seconds lands on frame k
scene.render.fps_base = scene.render.fps / fps
bpy.ops.import_scene.gltf(filepath=path)
shape = next(o for o in scene.objects if o.type == "MESH" and o.name != "poses")
points = []
for f in frames:
    scene.frame_set(f)
    evaluated = shape.evaluated_get(bpy.context.evaluated_depsgraph_get())
    points.append([list(evaluated.matrix_world @ v.co) for v in evaluated.data.vertices])
actions = [a.frame_range[:] for a in bpy.data.actions]
print("uam-probe:" + json.dumps({"objects": sorted(o.name for o in scene.objects),
                                 "frame_ranges": actions, "frames": points}))
