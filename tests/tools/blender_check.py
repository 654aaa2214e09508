# Reads beastmaster's exports of one creature with Blender's own default importers (Blender 3.4:
# File > Import > Wavefront (.obj), glTF 2.0, Stl, every option at its default) and checks what an
# artist would see (issue 15):
#   OBJ: one object per part (17 for a full creature), each with the material of its name and UVs;
#   glb (--merged): no surface twice: no two faces with the same corners, as many triangles as the
#        OBJ has quads times two;
#   STL: stands on +Z in millimetres: its box is the OBJ's (metres, Y up, read by Blender as Z up)
#        times 1000, and its height is 1000 times the OBJ file's own Y extent.
# usage: blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- OBJ GLB STL PARTS
import sys

import bpy
import numpy

# Debian 12 packages Blender 3.4.1 with NumPy 1.24, which removed the alias `numpy.bool` that the
# glTF importer's default shading mode ("Normals") still uses, so that importer fails on every
# mesh. The alias is put back (it was `bool`); the importer's code and options stay as shipped.
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def fail(message):
    print("blender_check: FAILED: " + message)
    sys.exit(1)


def clear():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    for m in list(bpy.data.meshes):
        bpy.data.meshes.remove(m)
    for m in list(bpy.data.materials):
        bpy.data.materials.remove(m)


def meshes():
    return sorted((o for o in bpy.data.objects if o.type == 'MESH'), key=lambda o: o.name)


def world_box(objects):
    lo, hi = [1e30] * 3, [-1e30] * 3
    for o in objects:
        for v in o.data.vertices:
            p = o.matrix_world @ v.co
            for k in range(3):
                lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
    return lo, hi


obj_path, glb_path, stl_path, parts = sys.argv[sys.argv.index("--") + 1:]
parts = int(parts)
version = bpy.app.version
print("blender_check: Blender %d.%d.%d" % version)

# OBJ, with the importer Blender 3.4 offers first (wm.obj_import).
clear()
bpy.ops.wm.obj_import(filepath=obj_path)
objs = meshes()
names = [o.name for o in objs]
if len(objs) != parts:
    fail("the OBJ gave %d objects, expected %d: %s" % (len(objs), parts, names))
for o in objs:
    mats = [m.name for m in o.data.materials if m]
    if mats != [o.name]:
        fail("object %s has materials %s, expected its own" % (o.name, mats))
    if len(o.data.uv_layers) != 1:
        fail("object %s has %d UV layers, expected 1" % (o.name, len(o.data.uv_layers)))
quads = sum(len(o.data.polygons) for o in objs)
if any(len(p.vertices) != 4 for o in objs for p in o.data.polygons):
    fail("the OBJ's faces are not all quads")
obj_lo, obj_hi = world_box(objs)
print("blender_check: OBJ: %d objects, each with its material and UVs: %s; %d quads" % (len(objs), ", ".join(names), quads))

# glb --merged: no face twice.
clear()
bpy.ops.import_scene.gltf(filepath=glb_path)
objs = meshes()
corners = {}
triangles = 0
for o in objs:
    mesh = o.data
    for p in mesh.polygons:
        key = tuple(sorted(tuple(round(c, 6) for c in (o.matrix_world @ mesh.vertices[v].co)) for v in p.vertices))
        corners[key] = corners.get(key, 0) + 1
        triangles += len(p.vertices) - 2
twice = sum(n - 1 for n in corners.values() if n > 1)
if twice:
    fail("the merged glb holds %d faces twice (the same corners)" % twice)
if triangles != 2 * quads:
    fail("the merged glb has %d triangles, the OBJ %d quads: expected twice as many" % (triangles, quads))
materials = sorted(m.name for m in bpy.data.materials)
if len(materials) != parts:
    fail("the merged glb has %d materials, expected %d" % (len(materials), parts))
print("blender_check: glb: %d object(s), %d triangles, no face twice, %d materials" % (len(objs), triangles, len(materials)))

# STL: Z up, millimetres.
clear()
bpy.ops.import_mesh.stl(filepath=stl_path)
objs = meshes()
stl_lo, stl_hi = world_box(objs)
for k, axis in enumerate("xyz"):
    for got, want in ((stl_lo[k], obj_lo[k] * 1000), (stl_hi[k], obj_hi[k] * 1000)):
        if abs(got - want) > 0.05:
            fail("the STL's %s bound is %.3f, expected %.3f (the OBJ's in millimetres)" % (axis, got, want))
ys = [float(line.split()[2]) for line in open(obj_path) if line.startswith("v ")]
height = (max(ys) - min(ys)) * 1000
if abs((stl_hi[2] - stl_lo[2]) - height) > 0.05:
    fail("the STL is %.3f high along Z, the creature %.3f mm" % (stl_hi[2] - stl_lo[2], height))
print("blender_check: STL: %.1f x %.1f x %.1f mm, standing on +Z (from z = %.1f to %.1f)"
      % (stl_hi[0] - stl_lo[0], stl_hi[1] - stl_lo[1], stl_hi[2] - stl_lo[2], stl_lo[2], stl_hi[2]))
print("blender_check: OK")
