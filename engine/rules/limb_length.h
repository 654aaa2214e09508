// A limb part made longer or shorter (issue 13 item 2) by rule A (thesis 4.4.1.1, 4.4.3): every
// long bone of the part (its proximal, shaft and distal joints) is stretched along its own axis by
// the factor about its proximal joint, and its shaft thickens by the allometric rule, as when a
// connection stretches it across a gap. A bone that hangs on another bone of the part (a phalanx
// on its metacarpal: its proximal joint lies at that bone's distal joint) first moves with that
// bone's end, so a digit grows as one chain and its joints stay closed. Used for upper arms,
// forearms, thighs, lower legs, and manus and pes (whose length is their metapodials' and
// digits': the carpals and tarsals, short bones of the wrist and ankle, keep their size).
#pragma once

#include <string>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/rules/allometry.h"

namespace bm {

struct LimbLengthResult {
  std::vector<std::string> moved;    // every bone stretched
  std::vector<BoneChange> changes;   // length and allometric diameter ratios
  std::vector<std::string> notes;    // bones that could not be stretched, and why
};

// Whether the rule stretches this bone: a long bone (proximal and distal joints), not a carpal or
// tarsal.
bool stretchesInLength(const BoneState& bone);

// Deforms the long bones of `part` in place (its skin and locators are the caller's).
LimbLengthResult lengthenLimbBones(PartState& part, float factor, const AllometryOptions& allometry = {});

}  // namespace bm
