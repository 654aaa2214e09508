// A rigged model becomes a library animal (issue 16; docs/formats.md "Importing a rigged
// model"): its joints mapped to slots (joint_map.h), its skin cut into parts at the joints
// (cut_parts.h), bones generated along its joint chain (import_bones.h), the builder's bone
// connections, targets and locators added (engine/builder/connections.h), the right parts made
// the mirrors of the left. Pure: the caller reads the file and writes the folder.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/import/cut_parts.h"
#include "engine/import/joint_map.h"
#include "engine/import/skinned_model.h"
#include "engine/part.h"

namespace bm::import {

// No animal is larger than this across (a blue whale is 30 m) or smaller (a shrew is 4 cm): past
// them the model's units are wrong (a horse modelled in millimetres is 2 km long).
constexpr float kMaxAnimalMetres = 100.0f;
constexpr float kMinAnimalMetres = 0.02f;
// A joint further than this share of the mesh's size outside its bounding box is not its joint.
constexpr float kJointOutsideShare = 0.25f;
// Left and right sides closer than this (metres, relative to the animal's size) are symmetric.
constexpr float kSymmetryShare = 2e-3f;

// Cut positions by the cut's distal slot name (cut_parts.h CutShifts): what a mapping file's
// "cuts" and the editor's import window give. A limb's entry moves that cut on both sides (the
// right parts are the left's mirrors); the two sides given different shifts are a problem.
using CutShiftEntries = std::vector<std::pair<std::string, int>>;

struct ImportOptions {
  std::string id;
  std::string name;
  JointMapEntries map;   // joint -> slot, before every naming rule (the mapping file's "joints")
  CutShiftEntries cuts;  // the mapping file's "cuts"
  // Called with the share done (0..1) as the import goes; from the thread the import runs on.
  std::function<void(float)> progress;
};

struct ImportResult {
  std::optional<Animal> animal;
  std::vector<std::string> problems;  // the animal is empty when any
  std::vector<std::string> notes;     // what the user should know (asymmetry, subdivision, plan)
  JointMapping mapping;               // every joint's slot (also when the mapping has problems)
  CutPreview preview;                 // the surface as cut and its cuts (empty when not cut)
};

// The shifts `entries` give, each limb's on both sides; a name that is no slot, the Chest (no cut
// ends there) and sides given different shifts are problems naming the entry.
CutShifts cutShiftsFrom(const CutShiftEntries& entries, std::vector<std::string>& problems);

ImportResult importAnimal(const SkinnedModel& model, const ImportOptions& options);

}  // namespace bm::import
