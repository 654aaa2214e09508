// The shoulder of an extra limb pair (issue 13 item 4): an extra upper arm (LtUpperArm2,
// RtUpperArm2) connecting to the chest on its back. In the thesis's 17 slots the scapula is the
// chest's, and the humerus meets it by type 1; the host chest's scapula belongs to its own
// foreleg, so the extra upper arm brings its own animal's scapula (engine/creature/extra_limbs.h)
// and the connection runs, on the out part only (the chest stays put, as every in part does):
//   6  ribs to scapula, seen from the scapula: the scapula moves rigidly onto the host's ribs of
//      its side, under the shoulder: its vertex nearest the rib vertex nearest the humerus's
//      proximal end (where the arm was placed on its socket) onto that rib vertex (the thesis
//      widens the ribs to the scapula instead; here the ribs belong to the in part);
//   1  the humerus to the scapula (limb stretch, engine/rules/limb_stretch.h), by the scapula's
//      connect and align locators, as a primary humerus meets its chest's scapula.
// The joints it makes: the humerus's end on the scapula, and the scapula on its rib.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/rules/connect_bones.h"

namespace bm {

// Whether `c` is an extra upper arm connecting to the chest.
bool isExtraShoulder(const PartConnection& c);

// The humerus -> own scapula entries of the arm's connection list for the chest; empty with a
// note when the arm carries no scapula.
BonePlan extraShoulderPlan(const PartState& arm);

// The chest's rib of the arm's side nearest the arm's scapula (its "shaft" joint), and the rib's
// joint nearest it; nullopt without scapula or ribs.
struct RibContact {
  const BoneState* rib = nullptr;
  std::string joint;
};
std::optional<RibContact> ribUnderScapula(const PartState& arm, const PartState& chest);

// Runs both rules on `arm`; fills the rules used, bone changes and notes of `st`, and the names
// of the bones moved.
void connectExtraShoulder(PartState& arm, const PartState& chest, const ConnectOptions& o, ConnectionStats& st,
                          std::vector<std::string>& moved);

}  // namespace bm
