// What a mesh export writes (issue 15, issue 12 item 4): the welded creature skin as the quad cage
// or as its Catmull-Clark limit surface (the smooth view, engine/skin/limit_surface.h), with an
// automatic UV layout (engine/skin/uv_unwrap.h) and smooth normals. The formats (io/export_*.h)
// only encode it.
//
// The UV layout is made on the cage and carried through each subdivision level linearly, per
// face: an original corner keeps its UV, an edge point takes the mean of its edge's two corner
// UVs in that face, a face point the mean of the face's four. So the islands of a smooth export
// are exactly those of the cage's, and a texture painted on one fits the other. Normals are the
// area-weighted vertex normals of the welded surface, so they run smoothly across part seams.
#pragma once

#include <string>
#include <vector>

#include "engine/skin/merge.h"
#include "engine/skin/uv_unwrap.h"

namespace bm {

struct ExportSurfaceOptions {
  int smoothLevels = 0;  // 0: the cage; 1..kMaxSmoothLevels: the limit surface after so many levels
  bool uvs = true;
  bool normals = true;
};

struct ExportSurface {
  MergedSurface surface;           // groups scaled with the levels (quad k's children are 4k..4k+3)
  UvLayout uv;                     // empty unless asked for
  std::vector<glm::vec3> normals;  // per vertex, unit (an unused vertex points up); empty unless asked for
  int smoothLevels = 0;
  std::string error;  // non-empty: the welded skin could not be smoothed (or was bad to begin with)
  bool ok() const { return error.empty(); }
};

// `welded` as a merged surface (engine/skin/merge.h, creature_surface.h). Levels outside
// 0..kMaxSmoothLevels are an error. Deterministic; O(quads x 4^levels) plus the unwrap of the cage.
ExportSurface exportSurface(const MergedSurface& welded, const ExportSurfaceOptions& options);

}  // namespace bm
