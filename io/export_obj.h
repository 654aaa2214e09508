// OBJ export of the welded creature skin (product.md, "Output contracts"; issue 15): welded
// vertices, quads kept, and per part an object, a group and a material (`o`, `g`, `usemtl`), so the
// parts arrive apart in Blender's default importer (objects), ZBrush (polygroups) and Maya
// (groups); with the surface's UV layout (`vt`) and smooth normals (`vn`) when it has them. Y-up
// metres unless another frame is asked for (io/export_frame.h); the comment line says which.
#pragma once

#include <filesystem>
#include <string>

#include "engine/skin/export_surface.h"
#include "io/atomic_file.h"
#include "io/export_frame.h"

namespace bm::io {

// The OBJ text: a comment line, "mtllib <mtl>" when `mtl` is given, every vertex ("v x y z", 9
// significant digits), every UV ("vt u v", when the surface has a layout), every normal ("vn x
// y z", one per vertex, turned into the frame, when it has normals), then per group "o <name>",
// "g <name>", "usemtl <name>" (with an mtl) and its quads ("f a b c d", "f a/t ...", "f a//n ..."
// or "f a/t/n ...", 1-based). Names have whitespace replaced by '_'. Deterministic.
std::string encodeObj(const ExportSurface& surface, const ExportFrame& frame = {}, const std::string& mtl = {});

// The material library beside it: one "newmtl <name>" per group, each its own clay tint.
std::string encodeMtl(const MergedSurface& surface);

// The .mtl file written next to `obj` (same name, extension .mtl).
std::filesystem::path mtlPathFor(const std::filesystem::path& obj);

// The OBJ and (with `withMtl`) its .mtl through one OutputSet, both or neither. Refuses (ok =
// false, nothing written) a surface that is not ok() or has a non-finite coordinate, naming the
// file and the vertex.
WriteResult writeObj(const std::filesystem::path& file, const ExportSurface& surface, const ExportFrame& frame = {},
                     bool withMtl = true);

// A surface as it was welded: the cage, no UVs, no normals (for callers that have only that).
ExportSurface plainSurface(const MergedSurface& welded);

}  // namespace bm::io
