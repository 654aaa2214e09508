// Seam smoothing (thesis 4.5.4): after the seam is snapped, the two skins are smoothed as one
// surface around it, then their volume is restored and the seam pairs are made coincident.
//
// 1. Neighbourhoods: for each vertex, the vertices within two quad edges, reaching across the
//    seam: whenever a vertex on the seam is gathered, its partner on the other part is gathered
//    too (the vertex itself and its own partner excluded). All neighbours weigh the same.
// 2. Weights: every out vertex smooths fully; an in vertex at distance d from the in border's
//    centre smooths fully for d <= e, with a linear falloff 1 - (d - e) / e for e < d < 2e, and
//    not at all beyond (the in part away from the seam is untouched). Beyond the thesis, each
//    in vertex's weight is scaled by (o - s) / (o + s), s and o its distances to the seam and to
//    the in part's other borders (0 where o <= s), so two seams of one part smooth disjoint
//    regions that fade out where they meet, and the order of connections matters less. Locked vertices (all other borders of either
//    part, so parts connected earlier need no care) never move.
// 3. `iterations` Jacobi steps p <- p + w (mean of neighbours - p) on both parts at once.
// 4. Volume restore: from each smoothed vertex, rays along its normal, both ways, from the vertex
//    and from `jitterRays` points around it in its tangent plane (robust at edges and corners,
//    as the thesis did with four), against the pre-smoothed surface of both parts (Embree, via
//    engine/query). The mean signed hit distance along the normal is the vertex's offset; the
//    offsets are averaged as signed distances over the same neighbourhoods (so the roughness is
//    not brought back; averaged as vectors they cancel round a thin tube) and applied along each
//    vertex's own normal to the vertices that moved. Beyond the thesis, the step runs `restorePasses`
//    times (each against the same pre-smoothed surface): one pass leaves a few percent of the
//    volume lost to the two-ring averaging, two passes well under one percent on tubes. A vertex whose rays all miss gets offset zero.
// 5. Each seam pair is set to the mean of its two positions (coincident again).
//
// Blending the snap (beyond the thesis; the skin stage's mode): given `outReference`, the out
// skin's positions before its border was snapped onto the in border (the in skin's reference is
// itself as given), step 3 averages p - k x reference for k = options.keepReference, and step 4
// applies 1 - k of its offsets. k = 1 averages the displacements only: the snap's jump is
// spread round the seam, nothing else moves and no volume is lost, so an animal connected
// where it sits (no snap) keeps the shape its builder made to the last bit, where averaging
// positions moved a T. rex tail root by 14 cm. k = 0 is the thesis's smoothing of positions,
// which rounds a real mismatch (a neck pushed into a chest, an eagle neck on a lion) better.
//
// Per-vertex work runs in parallel (TBB) into separate output arrays: results do not depend on
// the thread count. Cost O(iterations x V) plus a BVH build O(F log F) and O(V log F) rays.
// Never throws, never prints; bad input (pairing not ok, indices out of range) sets stats.error
// and changes nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/skin/seam.h"

namespace bm {

struct SmoothOptions {
  int iterations = 4;
  float envelope = 0;          // e, metres; <= 0: the in border's largest vertex distance from its centre
  bool volumeRestore = true;
  int restorePasses = 2;       // step 4 repeated: the second pass recovers what the averaged offsets missed
  int jitterRays = 4;          // extra rays per direction around the vertex, 90 degrees apart for 4
  float jitterRadius = 0.05f;  // of the vertex's mean edge length
  bool measureVolume = true;   // merge both parts along the seam and measure before and after
  // The thesis smooths the whole out part. On low-resolution parts (a 12-vertex limb ring) that
  // shrinks thin parts to a line faster than volume restore can bring them back, so the skin
  // stage applies the in part's falloff to the out part too (full within e of the seam).
  bool outFalloff = false;
  // Each smoothing step moves a vertex at most this fraction of its mean edge length (0: no
  // limit, the thesis). Keeps the seam blend local on coarse, thin parts.
  float maxStepFraction = 0;
  float keepReference = 1;     // k of "Blending the snap", used only with an outReference
};

struct SmoothStats {
  float maxMove = 0;           // metres, over all vertices, from entry to exit
  float meanMove = 0;          // over the vertices allowed to move (weight > 0)
  int outSmoothed = 0;         // vertices with weight > 0
  int inSmoothed = 0;
  float envelope = 0;          // the e used
  int restoreMisses = 0;       // vertices whose rays found no surface
  float largestPairGap = 0;    // seam pair distance before the final averaging
  bool volumeMeasured = false;
  double volumeBefore = 0;     // cubic metres, enclosed by the two parts welded at the seam,
  double volumeAfter = 0;      // open borders capped with fans (engine/mesh_checks.h)
  double milliseconds = 0;
  std::string error;
};

SmoothStats smoothSeam(QuadMesh& outSkin, QuadMesh& inSkin, const SeamPairing& pairing,
                       const std::vector<std::uint32_t>& outLocked,
                       const std::vector<std::uint32_t>& inLocked, const SmoothOptions& options = {},
                       const std::vector<glm::vec3>* outReference = nullptr);

}  // namespace bm
