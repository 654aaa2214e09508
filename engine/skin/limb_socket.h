// A socket for an extra limb, cut into a trunk's skin (issue 13 item 4): the quads of a k x k
// patch removed where the limb attaches, leaving a hole of 4k vertices, the border kind's count
// (a Shoulder's 16: a 4 x 4 patch, centred on a vertex; an odd k on a quad), so the limb's proximal border pairs, welds and is smoothed
// with it as with any socket the builder made. All quads before and after.
//
// The patch is the first, nearest to `target`, whose quads form a regular k x k grid (every
// inner vertex of valence 4, used by no other quad), none of whose vertices lies on a border
// already there or off the `side` half of the body (x * side > 0 in the part's own space, so
// the left and right sockets never meet at the midline). The inner vertices are dropped and the
// skin renumbered; every border loop is renumbered with it.
//
// The new loop follows the builder's ring convention (engine/quad/quad_kit.h) for the frame
// t = the hole's outward normal, u = `up` made orthogonal to t: it starts at the vertex
// nearest +u and runs from u towards s = u x t, so a limb snapped on with SnapAlign::Socket
// turns its dorsal side towards u.
//
// Cost: O(V + Q log Q) (candidate quads sorted by distance); deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"
#include "engine/part.h"

namespace bm {

struct SocketCutOptions {
  glm::vec3 target{0};   // where the socket's centre should be, on or near the skin
  glm::vec3 up{0, 1, 0};  // the socket's dorsal direction (see above)
  float side = 1.0f;     // +1: the socket lies at x > 0 (left), -1: at x < 0 (right)
  int patch = 3;         // k: the hole has 4k vertices (odd: centred on a quad; even: on a vertex)
  // Only quads facing this way (dot of unit normal with `facing` above `minFacing`) are tried.
  glm::vec3 facing{0, 1, 0};
  float minFacing = 0.0f;
};

struct SocketCut {
  bool ok = false;
  std::string error;                 // why no socket was cut (the skin is then unchanged)
  std::vector<std::uint32_t> loop;   // the new border, indices after renumbering
  std::vector<std::uint32_t> renumber;  // old vertex index -> new (kRemoved for dropped ones)
  static constexpr std::uint32_t kRemoved = 0xffffffffu;
};

// Orders a socket's boundary `loop` by the builder's ring convention for the frame (t = the hole's
// outward `normal`, u = `up` made orthogonal to t), as above; shared with the trunk socket.
void orderLikeRing(const QuadMesh& m, std::vector<std::uint32_t>& loop, const glm::vec3& normal, glm::vec3 up);

// Cuts the socket into `skin`, renumbers `borders` and appends {neighbour, loop} to them.
SocketCut cutLimbSocket(QuadMesh& skin, std::vector<Border>& borders, Slot neighbour, const SocketCutOptions& o);

}  // namespace bm
