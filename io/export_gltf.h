// glTF 2.0 binary (.glb) export of the creature skin (product.md; issue 15): the welded surface
// (engine/skin/export_surface.h: the cage or its smooth limit surface), Y-up metres, triangulated
// (glTF has no quads; each quad becomes (a,b,c), (a,c,d) and extras.quads says so), with NORMAL
// and TEXCOORD_0 when the surface has them, POSITION accessors with min/max as the Khronos
// validator requires. By default a node per part, each its own mesh; with `merged` one node
// ("merged") whose one mesh holds every vertex once and each part as a primitive with a material
// named after it. glTF gives a vertex one UV, so a vertex on a UV seam is written once per side,
// with the same position and normal (the surface is still one, and shades smoothly across).
#pragma once

#include <filesystem>
#include <string>

#include "engine/skin/export_surface.h"
#include "io/atomic_file.h"

namespace bm::io {

struct GlbOptions {
  bool merged = false;
  std::string mergedName = "merged";
};

// Deterministic bytes; false with `error` when the surface is not ok(), empty, has a non-finite
// coordinate or an index out of range.
bool encodeCreatureGlb(const ExportSurface& surface, const GlbOptions& options, std::string& bytes, std::string& error);

WriteResult writeCreatureGlb(const std::filesystem::path& file, const ExportSurface& surface, const GlbOptions& options = {});

}  // namespace bm::io
