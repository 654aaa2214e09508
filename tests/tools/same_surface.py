# Checks that a glb holds the surface an OBJ of the same creature holds, corner for corner: the
# glb's triangles, part after part, are the OBJ's quads split (a, b, c), (a, c, d) (docs/formats.md),
# each corner with the OBJ's position, UV (glTF's UV origin is the image's top left: v -> 1 - v)
# and normal. Reads both files with nothing but the standard library, independently of our writers.
# usage: python3 same_surface.py OBJ GLB
import json
import struct
import sys


def key(p, t, n):
    return tuple(p) + tuple(t) + tuple(n)


# Positions and UVs agree to the OBJ's printed digits (9 and 7 significant), normals to its 6.
TOLERANCE = [1e-6] * 3 + [1e-6] * 2 + [1e-5] * 3


def obj_corners(path):
    v, vt, vn, corners = [], [], [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append(tuple(map(float, w[1:4])))
        elif w[0] == "vt":
            vt.append(tuple(map(float, w[1:3])))
        elif w[0] == "vn":
            vn.append(tuple(map(float, w[1:4])))
        elif w[0] == "f":
            c = [tuple(int(i) - 1 for i in x.split("/")) for x in w[1:]]
            for tri in ((c[0], c[1], c[2]), (c[0], c[2], c[3])):
                corners.append(tuple(key(v[a], vt[b], vn[n]) for a, b, n in tri))
    return corners


def glb_corners(path):
    data = open(path, "rb").read()
    json_length = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + json_length])
    binary = data[20 + json_length + 8:]

    def read(accessor, width, fmt):
        a = gltf["accessors"][accessor]
        view = gltf["bufferViews"][a["bufferView"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        values = struct.unpack_from("<%d%s" % (a["count"] * width, fmt), binary, start)
        return [values[i:i + width] for i in range(0, len(values), width)]

    corners = []
    for mesh in gltf["meshes"]:
        for prim in mesh["primitives"]:
            at = prim["attributes"]
            pos, uv, nrm = read(at["POSITION"], 3, "f"), read(at["TEXCOORD_0"], 2, "f"), read(at["NORMAL"], 3, "f")
            idx = [i[0] for i in read(prim["indices"], 1, "I")]
            for t in range(0, len(idx), 3):
                corners.append(tuple(key(pos[i], (uv[i][0], 1 - uv[i][1]), nrm[i]) for i in idx[t:t + 3]))
    return corners


obj_path, glb_path = sys.argv[1:3]
a, b = obj_corners(obj_path), glb_corners(glb_path)
if len(a) != len(b):
    sys.exit("same_surface: %s has %d triangles, %s %d" % (obj_path, len(a), glb_path, len(b)))
for i, (ta, tb) in enumerate(zip(a, b)):
    for ca, cb in zip(ta, tb):
        if any(abs(x - y) > tol for x, y, tol in zip(ca, cb, TOLERANCE)):
            sys.exit("same_surface: triangle %d differs: %s in the OBJ, %s in the glb" % (i, ca, cb))
print("same_surface: %s and %s hold the same %d triangles, UVs and normals" % (obj_path, glb_path, len(a)))
