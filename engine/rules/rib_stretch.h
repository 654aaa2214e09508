// Type C for the ribs (thesis 3.2.3.4, 4.4.1.3; connection type 6): when a scapula moved sideways
// to meet its humerus, the ribs on its side stretch sideways by that move, weighted by
// sin(pi t) along each rib from head to tip, so both ends stay bound (to the vertebra and the
// sternum) and the rib cage widens smoothly.
#pragma once

#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/creature/creature_state.h"

namespace bm {

// Stretches the ribs of `side` by `lateralMove` metres along the unit `lateral` axis. Returns how
// many ribs it stretched (0 when the move is negligible). O(rib vertices).
int stretchRibsSideways(PartState& part, Side side, float lateralMove, const glm::vec3& lateral);

}  // namespace bm
