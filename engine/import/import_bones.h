// Bones for an imported animal (issue 16 item 5): generated from the model's joint chain with the
// builder's bone shapes (engine/builder/bone_shapes.h), in the counts of the nearest body plan
// where the model's joints do not give them (a Rigify spine of seven joints still gets a dog's 7
// cervicals, 13 thoracics and 7 lumbars), each sized to the skin around it and shrunk until it
// lies inside the model's closed skin. The right limbs' bones are the mirrors of the left's
// (the caller mirrors the parts).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/builder/skeleton.h"
#include "engine/builder/specimen.h"
#include "engine/import/cut_parts.h"
#include "engine/import/joint_map.h"
#include "engine/import/skinned_model.h"

namespace bm::import {

// The anatomical counts bones are made in where the joints do not give them.
struct PlanCounts {
  builder::BodyPlan plan = builder::BodyPlan::Quadruped;
  int cervical = 7, thoracic = 13, lumbar = 7, caudal = 20;
  int manusDigits = 5, pesDigits = 4;
};

// The nearest body plan: a bird's when a joint is a bird's (a rig this project wrote naming a
// carpometacarpus, tarsometatarsus, synsacrum or pygostyle; a Rigify bird metarig's `beak` or
// `feather` joints: an eagle's counts, 3 wing digits, 4 toes); else a trunk standing more upright
// than level is a biped's (a human's counts), else a quadruped's (a dog's). A rig this project
// wrote gives its own vertebra counts.
PlanCounts nearestPlan(const SkinnedModel& model, const JointMapping& mapping, const CutResult& cut);

struct BoneResult {
  builder::SlotBones bones;         // centre and left slots; right slots empty
  std::vector<std::string> problems;
  int shrunk = 0;                   // bones made smaller to lie inside the skin
  int fromModel = 0;                // bones whose mesh is the model's own (`<joint>_mesh`)
  std::vector<std::string> unusedMeshes;  // the model's bone meshes no bone took (left and centre)
};

// Bones are generated (above); a bone mesh of the model (`<Slot>_<Bone>_mesh` as this
// project's rig writes, or `<joint>_mesh` under a joint whose slot has one generated bone, or
// whose extras name the bone) then replaces the generated bone's mesh. Its joints and binding
// are carried over from the generated bone by nearest vertex, the generated mesh first fitted to
// the model's box, so every bone rule still finds its joints. Right-side meshes are left to the
// mirror of the left.
BoneResult generateBones(const SkinnedModel& model, const JointMapping& mapping, const CutResult& cut,
                         const PlanCounts& counts);

}  // namespace bm::import
