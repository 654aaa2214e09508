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

// The OBJ text: a comment line, every vertex ("v x y z", 9 significant digits), then per group
// "g <name>" and its quads ("f a b c d", 1-based). Group names have whitespace replaced by '_'.
// Deterministic.
std::string encodeObj(const MergedSurface& surface, const ExportFrame& frame = {});

// encodeObj through writeFileAtomic. Refuses (ok = false, nothing written) a surface that is
// not ok() or has a non-finite coordinate, naming the file and the vertex.
WriteResult writeObj(const std::filesystem::path& file, const MergedSurface& surface, const ExportFrame& frame = {});

}  // namespace bm::io
