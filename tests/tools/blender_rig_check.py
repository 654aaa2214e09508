# Reads beastmaster's rigged glb (assemble --rig) with Blender 3.4's own glTF importer (File >
# Import > glTF 2.0, every option at its default) and poses it as an artist would (issue 14):
#   one armature and one skinned mesh (a mesh object deformed by that armature);
#   rotating the left thigh's joint by 30 degrees in pose mode moves the left leg's skin (every
#   vertex of the lower leg and foot by over a centimetre) and leaves the head, the other three
#   limbs and the tail where they were (every vertex within 1e-5 m), measured on Blender's
#   evaluated (deformed) mesh; a vertex's part is the material of the faces around it;
#   with a Rigify-named file as well: its main chains carry Rigify's names.
# usage: blender -b --factory-startup --python-exit-code 1 --python blender_rig_check.py -- RIG.glb THIGH [RIGIFY.glb]
import math
import sys

import bpy
import numpy
from mathutils import Quaternion

# Debian 12's Blender 3.4.1 glTF importer still calls numpy.bool, which NumPy 1.24 removed (see
# blender_check.py); the alias is put back, nothing else changes.
if "bool" not in numpy.__dict__:
    numpy.bool = bool

# What "moved" and "still" mean, in metres (Blender keeps glTF's metres).
MOVED = 0.01
STILL = 1e-5


def fail(message):
    print("blender_rig_check: FAILED: " + message)
    sys.exit(1)


def clear():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)


def evaluated_positions(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    mesh = ev.to_mesh()
    out = [obj.matrix_world @ v.co for v in mesh.vertices]
    ev.to_mesh_clear()
    return out


def vertex_parts(obj):
    parts = [set() for _ in obj.data.vertices]
    names = [m.name if m else "" for m in obj.data.materials]
    for p in obj.data.polygons:
        for v in p.vertices:
            parts[v].add(names[p.material_index])
    return parts


args = sys.argv[sys.argv.index("--") + 1:]
rig_path, thigh = args[0], args[1]
print("blender_rig_check: Blender %d.%d.%d" % bpy.app.version)
clear()
bpy.ops.import_scene.gltf(filepath=rig_path)
armatures = [o for o in bpy.data.objects if o.type == 'ARMATURE']
skinned = [o for o in bpy.data.objects if o.type == 'MESH' and any(m.type == 'ARMATURE' for m in o.modifiers)]
if len(armatures) != 1:
    fail("%d armatures, expected one" % len(armatures))
if len(skinned) != 1:
    fail("%d skinned meshes, expected one: %s" % (len(skinned), [o.name for o in skinned]))
arm, skin = armatures[0], skinned[0]
if skin.modifiers[0].object != arm if skin.modifiers[0].type == 'ARMATURE' else True:
    fail("the skin is not deformed by the armature")
print("blender_rig_check: one armature (%d bones) and one skinned mesh (%d vertices, %d vertex groups)"
      % (len(arm.data.bones), len(skin.data.vertices), len(skin.vertex_groups)))
if thigh not in arm.pose.bones:
    fail("no bone %s" % thigh)

rest = evaluated_positions(skin)
pb = arm.pose.bones[thigh]
pb.rotation_mode = 'QUATERNION'
pb.rotation_quaternion = Quaternion((1.0, 0.0, 0.0), math.radians(30))
bpy.context.view_layer.update()
posed = evaluated_positions(skin)
parts = vertex_parts(skin)

moving = {"LtLowerLeg", "LtPes"}
still = {"Head", "Tail", "RtThigh", "RtLowerLeg", "RtPes", "LtUpperArm", "RtUpperArm", "LtForearm", "RtForearm",
         "LtManus", "RtManus"}
report = {}
for v, ps in enumerate(parts):
    if len(ps) != 1:
        continue  # a seam vertex belongs to two parts
    (part,) = ps
    d = (posed[v] - rest[v]).length
    lo, hi, n = report.get(part, (1e30, 0.0, 0))
    report[part] = (min(lo, d), max(hi, d), n + 1)
for part in sorted(report):
    lo, hi, n = report[part]
    print("blender_rig_check: %-11s %5d vertices moved %.6f to %.6f m" % (part, n, lo, hi))
for part in moving:
    if part not in report:
        fail("no vertex of %s" % part)
    if report[part][0] < MOVED:
        fail("a vertex of %s moved only %.6f m" % (part, report[part][0]))
for part in still:
    if part in report and report[part][1] > STILL:
        fail("a vertex of %s moved %.6f m" % (part, report[part][1]))
if "LtThigh" not in report or report["LtThigh"][1] < MOVED:
    fail("the left thigh's skin did not follow its joint")

if len(args) > 2:
    clear()
    bpy.ops.import_scene.gltf(filepath=args[2])
    arm = [o for o in bpy.data.objects if o.type == 'ARMATURE'][0]
    want = ["spine", "spine.001", "tail", "upper_arm.L", "forearm.L", "hand.L", "thigh.L", "shin.L", "foot.L",
            "toe.L", "thigh.R", "shin.R", "foot.R", "toe.R"]
    missing = [n for n in want if n not in arm.data.bones]
    if missing:
        fail("the Rigify-named rig lacks %s" % missing)
    print("blender_rig_check: Rigify names: %s" % ", ".join(want))
print("blender_rig_check: OK")
