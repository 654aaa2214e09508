// OBJ export of the merged creature skin (product.md, "Output contracts"): welded vertices,
// quads kept, one `g` group per part (ZBrush reads the groups as polygroups). Y-up metres unless
// another frame is asked for (io/export_frame.h); the comment line says which.
#pragma once

#include <filesystem>
#include <string>

#include "engine/skin/merge.h"
#include "io/atomic_file.h"
#include "io/export_frame.h"

namespace bm::io {

// The OBJ text: a comment line, "mtllib <mtl>" when `mtl` is given, every vertex ("v x y z", 9
// significant digits), then per group "g <name>", "usemtl <name>" (with an mtl) and its quads
// ("f a b c d", 1-based). Group names have whitespace replaced by '_'. The material per part is
// what keeps the parts apart in Blender's default OBJ import, which drops groups. Deterministic.
std::string encodeObj(const MergedSurface& surface, const ExportFrame& frame = {}, const std::string& mtl = {});

// The material library beside it: one "newmtl <name>" per group, each its own clay tint.
std::string encodeMtl(const MergedSurface& surface);

// The .mtl file written next to `obj` (same name, extension .mtl).
std::filesystem::path mtlPathFor(const std::filesystem::path& obj);

// The OBJ and (with `withMtl`) its .mtl through one OutputSet, both or neither. Refuses (ok =
// false, nothing written) a surface that is not ok() or has a non-finite coordinate, naming the
// file and the vertex.
WriteResult writeObj(const std::filesystem::path& file, const MergedSurface& surface, const ExportFrame& frame = {},
                     bool withMtl = true);

}  // namespace bm::io
