// --pose for `render` and `assemble` (docs/formats.md, "Pose"): a document is drawn and exported in
// the pose it was saved with, unless `--pose rest` asks for the rest pose or `--pose walk` (a
// comma-separated list of one-click poses, engine/rig/pose_presets.h) puts poses over it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/cli/creature_scene.h"
#include "engine/rig/pose.h"
#include "engine/rig/pose_presets.h"

namespace bm::app {

struct PoseChoice {
  bool rest = false;                 // --pose rest
  std::vector<PosePreset> presets;   // --pose walk,wings-spread: applied in order over the document's pose
};

// If args[i] is --pose, reads its value (i advances) and returns true, with `error` set when the
// value is not `rest` or a list of pose names. False for any other word.
bool parsePoseOption(const std::vector<std::string>& args, size_t& i, PoseChoice& choice, std::string& error);

// The creature of `loaded` (loadCreature) in the pose `choice` makes: `pose` the turns used, `state`
// and `welded` the posed state and welded skin (the rest ones for the rest pose).
struct PosedScene {
  Pose pose;
  std::shared_ptr<const CreatureState> state;
  MergedSurface welded;
};
// Empty on success, else one line: "FILE: pose: ..." naming the joint the creature lacks, or the
// one-click pose that does not apply to it and those that do.
std::string poseScene(const LoadedCreature& loaded, const std::filesystem::path& file, const PoseChoice& choice,
                      PosedScene& out);

// "walk, run, rear-up": the names of `presets`.
std::string posePresetList(const std::vector<PosePreset>& presets);

}  // namespace bm::app
