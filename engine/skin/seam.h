// Seam alignment (thesis 4.5.3): pairs the out part's border loop with the in part's border
// loop one to one, then snaps the out border onto the in border.
//
// Pairing: the closest (out, in) vertex pair starts both walks; the traversal direction of the
// in loop is the one whose first edge from the start points most like the out loop's first
// edge (largest dot product of the unit edge directions). When the two dot products are within
// `directionTieTolerance` (a border seen edge-on), the direction with the smaller total squared
// distance over all pairs decides. Beyond the thesis: when both loops are open boundaries of
// their skins, the direction is the one that keeps the welded surface consistently oriented
// (each paired edge run oppositely by the two parts' faces) and the start is the rotation with
// the least total squared distance. Loops must have the same length (>= 3) and in-range, distinct
// indices; anything else gives an invalid pairing with a message, and nothing moves.
//
// Cost O(K^2) for K-vertex loops (K is 8-24: a scan is cheaper than any index). Never throws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh.h"

namespace bm {

struct SeamPair {
  std::uint32_t out = 0;  // vertex index in the out skin
  std::uint32_t in = 0;   // vertex index in the in skin
};

struct SeamPairing {
  // inPosition[k]: the position in the in loop paired with position k of the out loop.
  std::vector<std::uint32_t> inPosition;
  std::vector<SeamPair> pairs;  // pairs[k] = {outLoop[k], inLoop[inPosition[k]]}
  bool reversed = false;        // the in loop is walked against its stored order
  std::string error;            // non-empty: no pairing
  bool ok() const { return error.empty() && !pairs.empty(); }
};

struct SeamOptions {
  float directionTieTolerance = 1e-3f;
};

SeamPairing pairBorders(const QuadMesh& outSkin, const std::vector<std::uint32_t>& outLoop,
                        const QuadMesh& inSkin, const std::vector<std::uint32_t>& inLoop,
                        const SeamOptions& options = {});

struct SeamStats {
  float largestGap = 0;  // metres, between paired vertices before snapping
  float meanGap = 0;
  double milliseconds = 0;
  std::string error;     // non-empty: nothing moved
};

// Pairs the loops and moves each out border vertex onto its in partner (bumps outSkin.version).
// `pairing` receives the pairing when given.
SeamStats alignSeam(QuadMesh& outSkin, const std::vector<std::uint32_t>& outLoop,
                    const QuadMesh& inSkin, const std::vector<std::uint32_t>& inLoop,
                    SeamPairing* pairing = nullptr, const SeamOptions& options = {});

}  // namespace bm
