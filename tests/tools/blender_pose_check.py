# Reads beastmaster's posed rigged glb (assemble --rig --pose) with Blender 3.4's own glTF importer
# (every option at its default) and the same creature's posed OBJ cage (assemble --obj --pose
# --no-uvs, our own skinning) with its own OBJ importer, and compares them (issue 14 item 4):
#   the armature comes in posed (the skin Blender deforms with it differs from the file's rest
#   skin by more than MOVED somewhere), and every vertex of Blender's deformed skin lies within
#   SAME of a vertex of our posed OBJ, and every OBJ vertex within SAME of Blender's: Blender's
#   skinning of the file's joints, inverse bind matrices and weights is our posed skin.
# usage: blender -b --factory-startup --python-exit-code 1 --python blender_pose_check.py -- RIG.glb POSED.obj
import sys

import bpy
import numpy
from mathutils.kdtree import KDTree

if "bool" not in numpy.__dict__:  # Debian 12's Blender 3.4.1 and NumPy 1.24 (blender_check.py)
    numpy.bool = bool

MOVED = 0.01  # metres: the pose turned something
SAME = 1e-4   # metres: float rounding of two importers' frames, far below a visible difference


def fail(message):
    print("blender_pose_check: FAILED: " + message)
    sys.exit(1)


def positions(obj, evaluated):
    if not evaluated:
        return [obj.matrix_world @ v.co for v in obj.data.vertices]
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = ev.to_mesh()
    out = [obj.matrix_world @ v.co for v in mesh.vertices]
    ev.to_mesh_clear()
    return out


def farthest(points, others):
    tree = KDTree(len(others))
    for i, p in enumerate(others):
        tree.insert(p, i)
    tree.balance()
    return max(tree.find(p)[2] for p in points)


rig_path, obj_path = sys.argv[sys.argv.index("--") + 1:][:2]
for o in list(bpy.data.objects):
    bpy.data.objects.remove(o, do_unlink=True)
bpy.ops.import_scene.gltf(filepath=rig_path)
skinned = [o for o in bpy.data.objects if o.type == 'MESH' and any(m.type == 'ARMATURE' for m in o.modifiers)]
if len(skinned) != 1:
    fail("%d skinned meshes, expected one" % len(skinned))
blender_posed = positions(skinned[0], True)
rest = positions(skinned[0], False)
moved = max((a - b).length for a, b in zip(blender_posed, rest))
print("blender_pose_check: Blender's posed skin moved up to %.4f m from the rest skin" % moved)
if moved < MOVED:
    fail("the armature came in at rest: the pose moved nothing")
bpy.ops.wm.obj_import(filepath=obj_path)
ours = [o for o in bpy.data.objects if o.type == 'MESH' and o not in skinned]  # an object per part
if not ours:
    fail("the OBJ gave no object")
our_posed = [p for o in ours for p in positions(o, False)]
a, b = farthest(blender_posed, our_posed), farthest(our_posed, blender_posed)
print("blender_pose_check: %d Blender vertices, %d of ours; farthest apart %.2e m and %.2e m" %
      (len(blender_posed), len(our_posed), a, b))
if max(a, b) > SAME:
    fail("Blender's posed skin is not ours: %.2e m apart" % max(a, b))
print("blender_pose_check: OK")
