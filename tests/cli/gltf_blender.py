# blender -b --python tests/cli/gltf_blender.py -- FLIGHT.glb EXPECTED.json: imports the glTF as
# a user would (File > Import > glTF 2.0) and checks what Blender made of it against
# EXPECTED.json (body names, keyframes, the central body's last position in flyer's axes,
# which are Blender's: z up). Exit 1 with the reason on a mismatch.
import json
import sys

import numpy

# Debian 12's Blender 3.4 importer still uses numpy.bool, which numpy 1.24 (Debian 12's)
# removed: restore the alias so the importer runs at all (the file is not the problem).
if not hasattr(numpy, "bool"):
    numpy.bool = bool
import bpy

glb, expected_path = sys.argv[sys.argv.index("--") + 1:][:2]
want = json.load(open(expected_path))
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
meshes = {o.name: o for o in bpy.data.objects if o.type == "MESH"}
problems = []
for name in want["bodies"]:
    if name not in meshes:
        problems.append(f"no object for body {name}")
if len(meshes) != len(want["bodies"]) + 1:  # the bodies and the membranes
    problems.append(f"{len(meshes)} mesh objects: {sorted(meshes)}")
actions = list(bpy.data.actions)
if len(actions) != 1:
    problems.append(f"{len(actions)} actions")
else:
    counts = {len(fc.keyframe_points) for fc in actions[0].fcurves}
    if counts != {want["keyframes"]}:
        problems.append(f"keyframes per curve {sorted(counts)}, expected {want['keyframes']}")
    if len(actions[0].fcurves) != 7 * len(want["bodies"]):
        problems.append(f"{len(actions[0].fcurves)} curves, expected 7 per body")
# The central body at the last keyframe (Blender frames are seconds x fps).
scene = bpy.context.scene
scene.frame_set(round(want["last_time_s"] * scene.render.fps / scene.render.fps_base))
body = meshes.get(want["bodies"][0])
if body is not None:
    got = list(body.matrix_world.translation)
    err = max(abs(a - b) for a, b in zip(got, want["last_position_m"]))
    if err > 1e-4:
        problems.append(f"central body at {got}, recording {want['last_position_m']} ({err} m)")
# The membranes follow their bodies: at the last keyframe every recorded membrane and tail
# vertex is where the skinned mesh has one.
wing = meshes.get("membranes")
if wing is not None:
    evaluated = wing.evaluated_get(bpy.context.evaluated_depsgraph_get())
    have = [evaluated.matrix_world @ v.co for v in evaluated.to_mesh().vertices]
    worst = max(min((h - type(h)(p)).length for h in have) for p in want["last_membrane_vertices_m"])
    if worst > 1e-3:
        problems.append(f"a membrane vertex {worst} m from the recording's at the last keyframe")
if problems:
    print("BLENDER FAIL: " + "; ".join(problems))
    sys.exit(1)
print(f"BLENDER OK: {len(meshes)} mesh objects, {want['keyframes']} keyframes, last position "
      f"within 1e-4 m, membranes within {worst:.2g} m")
