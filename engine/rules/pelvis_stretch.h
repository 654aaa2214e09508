// Type 8 (thesis 3.2.3.5, 4.4.1.4): the pelvis meets the femur of the thigh it connects to.
#pragma once

#include "engine/creature/creature_state.h"
#include "engine/rules/connect_bones.h"

namespace bm {

// Type 8: the pelvis moves in the sagittal axes only so that its acetabulum lines up with the
// femur, keeping its centre on the sagittal plane, then widens sideways on that side only, with
// the sacroiliac region kept (weight 0 at the midline rising smoothly to 1 at the acetabulum).
// `held` (the abdomen already holds another joint, ConnectContext): no move of the whole
// pelvis; this side carries the whole displacement with the same weight, so the midline and the
// other acetabulum stay.
bool moveAndWidenPelvis(PartState& out, const PartState& in, const BonePlanEntry& e,
                        const glm::vec3& lateral, bool held, ConnectionStats& stats);

}  // namespace bm
