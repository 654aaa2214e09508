// The joints a connection makes (thesis 4.4), listed so that any later state can be measured
// against them: every joint must still hold when the whole document has been evaluated, not
// only right after its own connection ran (docs/architecture.md, "Evaluation contract").
//   types 1, 2  each connected out bone's end joint and its connect locator on the in part (or
//               the in bone's nearest joint, for bones of one part)
//   manus, pes  the roots as type 1, and every digit bone's end joint with its neighbour's
//   types 3, 4  the junction vertebra's mid point and the in side's first (a vertebra's mid, or
//               the skull's base)
//   type 8      the pelvis's acetabulum and the femur's hip joint
// Types 5, 6, 7 and 9 only follow: they make no joint of their own.
#pragma once

#include <optional>
#include <vector>

#include "engine/creature/creature_state.h"

namespace bm {

// The joints connection `c` made, measured in `state` (the state right after its bone stage):
// each probe's madeDistance is the distance now. Cost: O(bones of both parts).
std::vector<JointProbe> connectionJoints(const CreatureState& state, const PartConnection& c);

// Where a joint end is in `state`; nullopt when its part, bone, joint or locator is gone.
std::optional<glm::vec3> jointEndPosition(const CreatureState& state, const JointEnd& e);

// The distance between a probe's two ends in `state`, or nullopt when either is gone.
std::optional<float> jointDistance(const CreatureState& state, const JointProbe& p);

}  // namespace bm
