// STL export for printing (product.md): the merged, welded skin made closed (open borders capped,
// with quads where the loop allows, engine/skin/merge.h), as binary STL triangles. Metres, +Y up
// (slicers usually want millimetres and +Z up: they scale and turn on import; we keep the
// project's one frame).
#pragma once

#include <filesystem>
#include <string>

#include "engine/mesh.h"
#include "engine/skin/merge.h"
#include "io/atomic_file.h"

namespace bm::io {

struct StlStats {
  int triangles = 0;
  CapStats caps;
};

// Binary STL bytes of a triangle mesh: 80-byte header, count, per triangle its unit facet
// normal (zero for a degenerate one), three corners and a zero attribute word. Little-endian.
std::string encodeStl(const TriMesh& mesh);

// Caps the welded skin's open borders (capWithQuads, then fans for what is left), triangulates
// and encodes it. Refuses (false, `error` naming the vertex) non-finite coordinates.
bool encodeClosedStl(const QuadMesh& welded, std::string& bytes, std::string& error, StlStats* stats = nullptr);

// encodeClosedStl, written atomically.
WriteResult writeStl(const std::filesystem::path& file, const QuadMesh& welded, StlStats* stats = nullptr);

}  // namespace bm::io
