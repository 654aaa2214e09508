// The border a second trunk's chest stands on (issue 13 item 4: a centaur's human chest on a
// horse's chest). The first chest keeps its neck border as the socket (the Neck slot stays empty:
// the second chest stands where the neck would leave), so the second chest needs a border of the
// NeckChest count (24) where it meets it; it has its abdomen border (40) there. That ring is
// closed the way the builder frames a neck hole in a chest's front cap: a ring of 4n vertices
// closes with an n x n grid, and the grid without its inner (n-2w) x (n-2w) quads is a band w
// cells wide around a hole of 4(n - 2w) vertices (40 -> 24 for n = 10, w = 2), all quads. The hole is
// the new border. Before it is closed the ring may be drawn out `length` metres along its outward
// normal into a tube of rings about as far apart as the ring's edges are long (a waist, for the
// lumbars a second chest brings), tapering to `waist` of its size; the hole's vertices sit on the
// last ring's shape, drawn in to `waist` of it and stood out of it by `drop` ring radii, so the
// band is a short tapering tube rather than a flat ledge.
//
// The new loop follows the ring convention of cutLimbSocket (engine/skin/limb_socket.h) for its
// outward normal and `up`. Refused, with the skin unchanged, when the border is missing or its
// count is not a multiple of 4 of at least 12.
//
// Cost: O(V + Q); deterministic.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "engine/skin/limb_socket.h"

namespace bm {

struct RingCapOptions {
  glm::vec3 up{0, 1, 0};  // the new border's dorsal direction
  float waist = 0.8f;     // the new border's size as a fraction of the ring's
  float drop = 0.15f;     // how far it stands out of the ring, in mean ring radii
  float length = 0.0f;    // metres of tube drawn out of the ring first (0: none)
  // How far the hole's centre moves towards `up`, in mean ring radii: the band is that much
  // narrower on the dorsal side and wider on the ventral side (0: centred).
  float dorsalShift = 0.0f;
  // The direction the hole should face (its outward normal), e.g. against the socket it will meet:
  // the hole is turned to it about its point farthest back from that direction (so the band's
  // far side stays where it is and the near side reaches out, never folding back over the tube).
  std::optional<glm::vec3> facing;
  // The hole's vertex count, 4(n - 2w) for a band w cells wide round a ring of 4n; 0: a band of
  // one cell (4n - 8).
  int hole = 0;
};

// Closes the border of `skin` towards `from` with a band around a hole; the border is replaced
// by {neighbour, the hole's loop}. New vertices and quads are appended (no renumbering).
SocketCut capRingWithSocket(QuadMesh& skin, std::vector<Border>& borders, Slot from, Slot neighbour,
                            const RingCapOptions& o);

}  // namespace bm
