// STL export for printing (product.md): the merged, welded skin made closed (open borders capped,
// with quads where the loop allows, engine/skin/merge.h), as binary STL triangles. By default in
// millimetres with +Z up (io/export_frame.h), what slicers and Blender read without a setting;
// the 80-byte header says the frame.
#pragma once

#include <filesystem>
#include <string>

#include "engine/mesh.h"
#include "engine/skin/merge.h"
#include "io/atomic_file.h"
#include "io/export_frame.h"

namespace bm::io {

struct StlStats {
  int triangles = 0;
  CapStats caps;
};

// Binary STL bytes of a triangle mesh: 80-byte header (`header`, cut to 79 bytes), count, per triangle its unit facet
// normal (zero for a degenerate one), three corners and a zero attribute word. Little-endian.
std::string encodeStl(const TriMesh& mesh, const std::string& header = "beastmaster");

// Caps the welded skin's open borders (capWithQuads, then fans for what is left), triangulates
// and encodes it. Refuses (false, `error` naming the vertex) non-finite coordinates.
bool encodeClosedStl(const QuadMesh& welded, std::string& bytes, std::string& error, StlStats* stats = nullptr,
                     const ExportFrame& frame = kStlDefaultFrame);

// encodeClosedStl, written atomically.
WriteResult writeStl(const std::filesystem::path& file, const QuadMesh& welded, StlStats* stats = nullptr,
                     const ExportFrame& frame = kStlDefaultFrame);

}  // namespace bm::io
