// Skin for inserted and removed vertebrae (thesis 4.5.2). Skin follow cannot move skin over a
// vertebra that had no reference state, so when a type B connection inserted vertebrae the out
// border is extruded along the spine curve; when it removed some, the border is pulled back.
//
// extrudeBorder: the out border moves to the far end of the curve and new edge loops fill in
// behind it. The border's vertex indices never change (sidecars point at them): new vertices
// are appended at the end of the positions array, the quads that used border vertices are
// re-wired to the first new ring (placed where the border was), and K quads per new segment are
// appended. The curve is translated so it starts at the out border's centre; the extrusion
// length is the arc length to the curve point closest to the in border's centre, divided into
// round(length / segment) segments, the segment defaulting to the existing ring spacing next
// to the border (mean length of the border vertices' edges leading away from it). Ring i of N
// sits at curve(i L / N) plus i/N of the offset between the curve's end and the in centre, its
// shape the border's, turned about the axis n_out x n_target by i/N of the signed angle between
// the out border's normal and the target normal (the in border's outward normal, negated: both
// then point along the connection). The result keeps the mesh's orientation and all quads.
//
// shortenBorder: no new topology. The border moves rigidly onto the in border's frame (centre
// together, normal turned as above); the skin behind it within `region` (measured along the
// out normal) follows with a smoothstep share g of the border's move. Along the axis the map
// s -> s - g(s) D has slope >= 1 - 1.5 D / region > 0 for region >= 3 D (the default), so
// rings keep their order and never cross.
//
// Both: O(V + F), deterministic, never throw or print; bad input sets stats.error, no change.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm {

class SpineCurve;

struct ExtrudeOptions {
  glm::vec3 inCentre{0};
  glm::vec3 inNormal{0, 0, 1};  // the in border's outward normal (engine/creature/placement.h borderFrame)
  float segmentLength = 0;      // metres; <= 0: the existing ring spacing at the border
  int maxSegments = 256;
};

struct ExtrudeStats {
  int ringsAdded = 0;
  float segmentLength = 0;  // as used (length / rings)
  float length = 0;         // metres of curve extruded along
  float turnAngle = 0;      // radians, signed about the turn axis
  float endOffset = 0;      // metres between the curve's end and the in centre, spread over the rings
  double milliseconds = 0;
  std::string error;
};

// `curve`: a polyline running from (about) the out border towards the in border.
// `newRings` (optional) receives the new loops, nearest the part first; each is in the
// border's order, so newRings[i][k] continues border[k].
ExtrudeStats extrudeBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const std::vector<glm::vec3>& curve, const ExtrudeOptions& options,
                           std::vector<std::vector<std::uint32_t>>* newRings = nullptr);

// The same along a spine curve, trimmed to start at arc length `fromArc` (the out vertebrae's
// end) and sampled every ~segment / 4.
ExtrudeStats extrudeBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const SpineCurve& curve, float fromArc, const ExtrudeOptions& options,
                           std::vector<std::vector<std::uint32_t>>* newRings = nullptr);

struct ShortenOptions {
  glm::vec3 inCentre{0};
  glm::vec3 inNormal{0, 0, 1};  // the in border's outward normal
  float region = 0;             // metres behind the border that follow; < 3 x the move: 3 x the move
};

struct ShortenStats {
  float distance = 0;   // metres the border centre moved
  float region = 0;
  int verticesMoved = 0;
  double milliseconds = 0;
  std::string error;
};

ShortenStats shortenBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const ShortenOptions& options);

}  // namespace bm
