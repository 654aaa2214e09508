// Which slot each joint of an imported model belongs to (issue 16 item 2, docs/formats.md
// "Joint names on import"): a mapping file's entries first, then the slot a rig this project
// wrote names in its joints' extras, our own joint names (`LtThigh_Femur`), Mixamo's
// (`mixamorig:LeftUpLeg`) and Blender Rigify metarig names (`thigh.L`, `spine.003`). A joint
// below the head, a hand or a foot that none of these names (a finger, a toe, a jaw, a face
// bone) goes with that slot.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/anatomy.h"
#include "engine/import/skinned_model.h"

namespace bm::import {

using JointMapEntries = std::vector<std::pair<std::string, std::string>>;  // joint name -> slot name

struct JointMapping {
  std::vector<std::optional<Slot>> slotOf;  // per joint
  std::vector<std::string> problems;        // each names the joints or the entry concerned
  bool ok() const { return problems.empty(); }
};

// Maps every joint; a joint that cannot be mapped, a map entry naming no joint or no slot, and a
// slot the animal needs without any joint (every slot but the Tail) are problems.
JointMapping mapJoints(const SkinnedModel& model, const JointMapEntries& userMap);

// The slot a joint name gives by itself (our own, Mixamo or Rigify limb names); nullopt when the
// name alone does not tell (Rigify spine.NNN, unknown names).
std::optional<Slot> slotFromJointName(const std::string& name);

// The name of the joint on the other side by the usual conventions: Rigify's `.L` / `.R` (with
// any `.001` after it), `_L` / `_R`, `_L_` / `_R_` and `L_` / `R_`, Mixamo's `Left` / `Right` (after any
// `prefix:`), our own `Lt` / `Rt`; nullopt for a name of no side (`spine.003`).
std::optional<std::string> mirrorJointName(const std::string& name);

}  // namespace bm::import
