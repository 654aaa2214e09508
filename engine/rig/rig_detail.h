// Internal to engine/rig: the chains the hierarchy was built from, which the Rigify names follow.
#pragma once

#include <array>
#include <vector>

#include "engine/rig/joints.h"

namespace bm::rig_detail {

struct RigChains {
  std::vector<int> spine;                   // pelvis (when present) forward to the skull
  std::vector<int> tail;                    // from the sacrum backwards
  int jaw = -1;
  std::array<int, kPartSlotCount> main{};   // per slot: its limb segment's joint, its hand or foot (-1: none)
  std::array<int, 2> shoulder{-1, -1};      // left, right scapula
  std::array<std::vector<int>, 2> toe;      // left, right pes: the phalanges of its longest toe
  RigChains() { main.fill(-1); }
};

// Default names: `<Slot>_<Bone>` with the bone's side prefix dropped when the slot has it.
std::string defaultJointName(Slot slot, std::string_view bone);
void applyRigifyNames(Rig& rig, const RigChains& chains);
// Any duplicate name gets `_2`, `_3`, ... (two bones of one part never share a name; this keeps
// the promise of unique names even for a hand-edited part that breaks that).
void makeNamesUnique(Rig& rig);

}  // namespace bm::rig_detail
