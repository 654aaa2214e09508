// glTF 2.0 binary (.glb) export of the creature skin (product.md): one named node per part,
// Y-up metres, triangulated (glTF has no quads; each quad becomes (a,b,c), (a,c,d), so the
// quads can be rebuilt), POSITION accessors with min/max as the Khronos validator requires.
// With `merged`, instead, one node ("merged") holds the welded surface as one mesh: every vertex
// once, with a normal, and each part a primitive with a material named after it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/skin/merge.h"
#include "io/atomic_file.h"

namespace bm::io {

struct GlbOptions {
  bool merged = false;
  std::vector<Weld> welds;       // for the merged mesh (part indices into the list given)
  std::string mergedName = "merged";
};

// Deterministic bytes; false with `error` when a mesh is empty, null, has a non-finite
// coordinate or an index out of range, or the welds are bad.
bool encodeCreatureGlb(const std::vector<MergeInput>& parts, const GlbOptions& options, std::string& bytes,
                       std::string& error);

WriteResult writeCreatureGlb(const std::filesystem::path& file, const std::vector<MergeInput>& parts,
                             const GlbOptions& options = {});

}  // namespace bm::io
