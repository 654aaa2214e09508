// --pose (contract in pose_option.h).
#include "app/cli/pose_option.h"

#include <algorithm>

#include "engine/creature/stand.h"

namespace bm::app {

std::string posePresetList(const std::vector<PosePreset>& presets) {
  std::string s;
  for (PosePreset p : presets) s += (s.empty() ? "" : ", ") + std::string(posePresetName(p));
  return s.empty() ? "none" : s;
}

bool parsePoseOption(const std::vector<std::string>& args, size_t& i, PoseChoice& c, std::string& error) {
  if (args[i] != "--pose") return false;
  std::vector<PosePreset> all(std::begin(kAllPosePresets), std::end(kAllPosePresets));
  if (i + 1 >= args.size() || args[i + 1].empty() || args[i + 1].rfind("--", 0) == 0) {
    error = "--pose needs a value: rest, or one or more of " + posePresetList(all) + " (comma-separated)";
    return true;
  }
  const std::string v = args[++i];
  c = {};
  if (v == "rest") {
    c.rest = true;
    return true;
  }
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t comma = std::min(v.find(',', start), v.size());
    const std::string name = v.substr(start, comma - start);
    const std::optional<PosePreset> p = posePresetFromName(name);
    if (!p) {
      error = "--pose '" + name + "': expected rest, or one or more of " + posePresetList(all) + " (comma-separated)";
      return true;
    }
    c.presets.push_back(*p);
    start = comma + 1;
  }
  return true;
}

std::string poseScene(const LoadedCreature& loaded, const std::filesystem::path& file, const PoseChoice& choice,
                      PosedScene& out) {
  const std::shared_ptr<const CreatureState>& rest = loaded.evaluation.state;
  const Document& doc = loaded.document.document;
  out.state = rest;
  out.welded = loaded.welded;
  out.pose = choice.rest ? Pose{} : doc.pose;
  if (isRestPose(out.pose) && choice.presets.empty()) return {};
  const PoseRig rig = makePoseRig(*rest);
  if (!rig.ok()) return file.string() + ": pose: " + rig.error;
  const Library& lib = loaded.subdivided ? *loaded.subdivided : loaded.library->library;
  const BodyPlan plan = bodyPlan(rig.rig, *rest, creatureFeet(lib, doc));
  const std::vector<PosePreset> offered = availablePosePresets(plan);
  for (PosePreset p : choice.presets) {
    if (std::find(offered.begin(), offered.end(), p) == offered.end())
      return file.string() + ": --pose " + std::string(posePresetName(p)) + " does not apply to this creature (its poses: " +
             posePresetList(offered) + ")";
    out.pose = applyPosePreset(p, rig.rig, plan, out.pose);
  }
  PosedCreature posed = poseCreature(rig, rest, out.pose);
  if (!posed.ok()) return file.string() + ": pose: " + posed.error;
  out.state = posed.state;
  out.welded = std::move(posed.welded);
  return {};
}

}  // namespace bm::app
