// Transition band: joins a part's open border of one vertex count to a socket of another
// through rows of quads (issue 16 item 4), so parts of different resolutions (part format 1 and
// 2, an imported high-resolution animal and a built-in one) connect. All quads: no triangles, no
// n-gons.
//
// The band is carved out of the part, not added to it: the border ring is drawn into the part
// along its last span (to R / (R + 1) of it for R rows), and R rows of quads fill the room between
// it and a new ring of the wanted count laid on the curve where the border was (a closed
// Catmull-Rom curve through the old border, parameterised by arc length), evenly spaced along
// it (each ring of the band by the ring before it), so the seam ring is as even as a socket's.
// The part keeps its length and silhouette; the new ring becomes the border, so the seam pairs
// one to one with the socket as before. The skin stage then moves the band with the snap
// (carrySnap) and lays it again after smoothing (relayBand).
//
// One row takes a ring of a vertices to one of b (a > b, or the other way round): each of the b
// edges of the coarser ring faces one edge of the finer ring (a plain quad) or three (the
// 3-to-1 pattern: four quads around two inner vertices of valence 3), d = (a - b) / 2 of them
// three, spread evenly and, about the loop's first vertex, mirror-symmetrically. One row joins
// counts up to 3:1; larger ratios take several rows whose counts step geometrically, by fours
// when the two counts differ by a multiple of 4 (12 to 40: 12, 20, 40). So when they do (every
// pair of the two part formats' counts), each row has an even number of 3-to-1 columns and a
// centre part whose loop starts on its midplane (the ring convention, engine/quad/quad_kit.h)
// gets a band that is its own mirror image; an odd number of them (16 to 14) cannot be.
//
// Limits: both counts at least kMinBandCount; their sum even (every quad mesh's boundary has an
// even number of edges, so an all-quad annulus joins only two even or two odd rings); at most
// kMaxBandRows rows, a ratio of 3^kMaxBandRows = 81. The same loop, in the same order, gives the
// same band, so the left and right parts of a mirror pair (same indices, mirrored positions) get
// mirror-image bands. Pure: no I/O, never throws.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/mesh.h"

namespace bm {

// The smallest ring a band joins (a triangle ring, the smallest loop a quad mesh can have).
inline constexpr int kMinBandCount = 3;
// The most rows a band has; each row joins counts up to 3:1, so 81:1 in all.
inline constexpr int kMaxBandRows = 4;

// The ring counts of the band from `from` to `to`, both ends included (from == to: {from});
// empty, with `error` saying why, when no all-quad band joins them.
std::vector<int> bandRingCounts(int from, int to, std::string* error = nullptr);

// A band made: its size, and where each vertex it moved or made sits (the new border's
// vertices excepted): its parameter along the loop and its share of the way from the ring before
// the old border (0) to the new border (1), as it would sit in the old last span.
struct TransitionBand {
  struct Place {
    std::uint32_t vertex = 0;
    double t = 0;
    float share = 0;
  };
  int rows = 0;           // rows of quads added (0: the counts already matched)
  int quadsAdded = 0;
  int verticesAdded = 0;
  std::vector<Place> places;
  std::vector<double> borderT;  // the parameter of each vertex of the new border, in loop order
  // The ring before the old border: for each old border vertex, the vertices whose mean it was
  // drawn towards (its neighbours off the border), and its parameter along the loop.
  std::vector<std::vector<std::uint32_t>> ringBefore;
  std::vector<double> oldT;
  std::string error;      // non-empty: nothing changed
  bool ok() const { return error.empty(); }
};

// Replaces `loop`, an open boundary loop of `skin` (each edge on exactly one quad), by a new
// loop of `count` vertices joined to it by a transition band. `loop` receives the new loop; the
// old loop's vertices stay (moved into the part) and no existing vertex is renumbered, so other
// borders and seam pairs on `skin` stay valid. Bumps skin.version when it changes anything.
TransitionBand addTransitionBand(QuadMesh& skin, std::vector<std::uint32_t>& loop, int count);

// After the band's border (`border`, the loop addTransitionBand gave) was snapped onto its
// socket from `before` (the skin's positions before the snap): moves every vertex of the band by
// the border's move at its parameter (linear between border vertices) times its share, so the
// band and the drawn-in ring carry the snap as the old last span would have (linearly from the
// ring before it), not the band's rows alone. Without this a snap longer than a row folds them.
// Lays every vertex of the band anew between the ring before the old border and the border as
// they now are (closed Catmull-Rom curves through each, at the loop's parameters), at its
// parameter and share, as when it was made. The skin stage runs it after smoothing: the two-ring
// average, which a plain span of quads takes in its stride, folds a row half a span high whose
// 3-to-1 columns have vertices of valence 3 (a fold of up to 140 degrees on the griffin's neck);
// re-laid, the band lies on the smoothed surface as the old last span's quads did.
void relayBand(QuadMesh& skin, const TransitionBand& band, const std::vector<std::uint32_t>& border);

void carrySnap(QuadMesh& skin, const TransitionBand& band, const std::vector<std::uint32_t>& border,
               const std::vector<glm::vec3>& before);

// The band with its vertex indices mapped old -> new by `renumber` (engine/skin/cut_rings.h's:
// kCutVertex for a vertex that went); nullopt when one of its vertices went (the band is no
// longer whole).
std::optional<TransitionBand> renumberedBand(const TransitionBand& band, const std::vector<std::uint32_t>& renumber);

}  // namespace bm
