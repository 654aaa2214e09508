// Posing (engine/rig/pose.h) and the one-click poses (pose_presets.h) on the example creatures:
// the rest pose is the rest skin, a turned joint moves only the skin weighted to its subtree and
// its bones rigidly, and each preset reads as its name says (measured on the posed skin: which
// feet leave the ground, where the wing tips go).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

#include "engine/creature/evaluate.h"
#include "engine/creature/stand.h"
#include "engine/rig/pose.h"
#include "engine/rig/pose_presets.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"

using namespace bm;

namespace {

const Library& poseLib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

struct Example {
  Document doc;
  std::shared_ptr<const CreatureState> state;
  PoseRig rig;
  BodyPlan plan;
};

const Example& example(const std::string& name) {
  static std::map<std::string, Example> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Example e;
  io::LoadedDocument ld = io::loadDocument(std::string(BM_ASSETS_DIR) + "/../examples/" + name + ".beast.json");
  REQUIRE(ld.problems.empty());
  e.doc = ld.document;
  Evaluation ev = evaluate(poseLib(), e.doc, {}, &skinStage);
  REQUIRE(ev.state);
  e.state = ev.state;
  e.rig = makePoseRig(*e.state);
  REQUIRE(e.rig.ok());
  e.plan = bodyPlan(e.rig.rig, *e.state, creatureFeet(poseLib(), e.doc));
  return cache.emplace(name, std::move(e)).first->second;
}

float lowestOf(const CreatureState& s, Slot slot) {
  float y = 1e9f;
  for (const glm::vec3& p : s.part(slot)->skin.positions) y = std::min(y, p.y);
  return y;
}

float weightOnAny(const VertexWeights& w, const std::vector<char>& joints) {
  float sum = 0;
  for (int k = 0; k < w.count; ++k)
    if (joints[w.joint[std::size_t(k)]]) sum += w.weight[std::size_t(k)];
  return sum;
}

}  // namespace

TEST_CASE("pose: XYZ Euler degrees and quaternions convert both ways", "[rig][pose]") {
  std::mt19937 rng(14);
  std::uniform_real_distribution<float> angle(-179.0f, 179.0f), pitch(-89.0f, 89.0f);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 e(angle(rng), pitch(rng), angle(rng));
    const glm::quat q = poseRotation(e);
    CHECK(glm::length(poseEulerDegrees(q) - e) < 1e-2f);
    const glm::quat back = poseRotation(poseEulerDegrees(q));
    CHECK(std::abs(glm::dot(q, back)) > 1.0f - 1e-6f);
  }
  // R = Rz Ry Rx: X first. 90 about X then 90 about Z takes +Y to +Z, then +Z stays.
  const glm::vec3 y = poseRotation({90, 0, 90}) * glm::vec3(0, 1, 0);
  CHECK(glm::length(y - glm::vec3(0, 0, 1)) < 1e-6f);
}

TEST_CASE("pose: the rest pose is the rest skin; skinning at rest moves nothing", "[rig][pose]") {
  const Example& e = example("griffin");
  const PosedCreature empty = poseCreature(e.rig, e.state, {});
  REQUIRE(empty.ok());
  CHECK(empty.state == e.state);
  CHECK(empty.welded.mesh.positions == e.rig.welded.mesh.positions);
  const PosedCreature zero = poseCreature(e.rig, e.state, {{"LtThigh_Femur", glm::vec3(0)}});
  CHECK(zero.state == e.state);
  // The skinning itself at rest: the same code the posed skin runs.
  const std::vector<glm::vec3> rest = skinPositions(e.rig.welded.mesh.positions, e.rig.weights,
                                                    globalTransforms(e.rig.rig, restPose(e.rig.rig)), e.rig.inverseBind);
  float worst = 0;
  for (std::size_t v = 0; v < rest.size(); ++v) worst = std::max(worst, glm::length(rest[v] - e.rig.welded.mesh.positions[v]));
  CHECK(worst < 1e-5f);
}

TEST_CASE("pose: a turned joint moves only the skin weighted to it or below it, and its bones rigidly", "[rig][pose]") {
  const Example& e = example("griffin");
  const int thigh = e.rig.rig.find("LtThigh_Femur");
  REQUIRE(thigh >= 0);
  std::vector<char> subtree(e.rig.rig.joints.size(), 0);
  for (int j : jointSubtree(e.rig.rig, thigh)) subtree[std::size_t(j)] = 1;
  const PosedCreature p = poseCreature(e.rig, e.state, {{"LtThigh_Femur", {30, 0, 0}}});
  REQUIRE(p.ok());
  int still = 0, moved = 0;
  for (std::size_t v = 0; v < p.welded.mesh.positions.size(); ++v) {
    const float w = weightOnAny(e.rig.weights.vertices[v], subtree);
    const float d = glm::length(p.welded.mesh.positions[v] - e.rig.welded.mesh.positions[v]);
    if (w == 0.0f) {
      CHECK(d < 1e-5f);
      ++still;
    } else if (w == 1.0f) {
      CHECK(d > 1e-3f);
      ++moved;
    }
  }
  CHECK(still > 1000);
  CHECK(moved > 100);
  // Head, tail and the other legs' bones do not move; the left femur turns rigidly about its head.
  for (Slot s : {Slot::Head, Slot::Tail, Slot::RtThigh, Slot::RtPes, Slot::LtManus})
    for (std::size_t b = 0; b < e.state->part(s)->bones.size(); ++b)
      CHECK(p.state->part(s)->bones[b].mesh.positions == e.state->part(s)->bones[b].mesh.positions);
  const BoneState* restFemur = e.state->part(Slot::LtThigh)->findBone("LtFemur");
  const BoneState* posedFemur = p.state->part(Slot::LtThigh)->findBone("LtFemur");
  REQUIRE(restFemur);
  const auto& a = restFemur->mesh.positions;
  const auto& b = posedFemur->mesh.positions;
  CHECK(glm::length(b.back() - a.back()) > 1e-3f);
  for (std::size_t i = 1; i < a.size(); i += 7)
    CHECK(std::abs(glm::length(b[i] - b[0]) - glm::length(a[i] - a[0])) < 1e-5f);
  // The part skins carry the welded skin's posed vertices.
  CHECK(p.state->part(Slot::LtPes)->skin.positions != e.state->part(Slot::LtPes)->skin.positions);
  CHECK(p.state->part(Slot::Head)->skin.positions == e.state->part(Slot::Head)->skin.positions);
}

TEST_CASE("pose: a joint the creature lacks is an error naming it", "[rig][pose]") {
  const Example& e = example("griffin");
  const PosedCreature p = poseCreature(e.rig, e.state, {{"LtThigh_Femur", {10, 0, 0}}, {"LtWing_Bogus", {5, 0, 0}}});
  CHECK_FALSE(p.ok());
  CHECK(p.error.find("\"LtWing_Bogus\"") != std::string::npos);
}

TEST_CASE("pose presets: offered by body plan", "[rig][pose]") {
  using P = PosePreset;
  auto offered = [](const std::string& n) { return availablePosePresets(example(n).plan); };
  CHECK(offered("griffin") == std::vector<P>{P::Walk, P::Run, P::RearUp, P::WingsSpread, P::WingsFolded});
  CHECK(offered("long_necked_dog") == std::vector<P>{P::Walk, P::Run, P::RearUp});
  CHECK(offered("minotaur") == std::vector<P>{P::Walk, P::Run});  // a biped: nothing to rear up on
  CHECK(offered("dragon") == std::vector<P>{P::Walk, P::Run, P::RearUp, P::WingsSpread, P::WingsFolded});
  for (PosePreset p : kAllPosePresets) CHECK(posePresetFromName(posePresetName(p)) == p);
}

TEST_CASE("pose presets: a quadruped's walk lifts the left forefoot, the other three stay down", "[rig][pose]") {
  const Example& e = example("long_necked_dog");
  const Pose walk = applyPosePreset(PosePreset::Walk, e.rig.rig, e.plan, {});
  REQUIRE(!walk.empty());
  const PosedCreature p = poseCreature(e.rig, e.state, walk);
  REQUIRE(p.ok());
  const float lift = 0.02f;  // metres: a paw clearly off the ground
  CHECK(lowestOf(*p.state, Slot::LtManus) - lowestOf(*e.state, Slot::LtManus) > lift);
  for (Slot s : {Slot::RtManus, Slot::LtPes, Slot::RtPes}) {
    INFO(slotName(s));
    CHECK(std::abs(lowestOf(*p.state, s) - lowestOf(*e.state, s)) < lift);
  }
  // The tail stays where it was; the head comes a little down.
  CHECK(p.state->part(Slot::Tail)->skin.positions == e.state->part(Slot::Tail)->skin.positions);
  CHECK(lowestOf(*p.state, Slot::Head) < lowestOf(*e.state, Slot::Head) - 0.01f);
}

TEST_CASE("pose presets: rear up lifts the forefeet; wings spread reach further out than folded", "[rig][pose]") {
  const Example& e = example("griffin");
  const PosedCreature rear = poseCreature(e.rig, e.state, applyPosePreset(PosePreset::RearUp, e.rig.rig, e.plan, {}));
  REQUIRE(rear.ok());
  CHECK(lowestOf(*rear.state, Slot::LtManus) > lowestOf(*e.state, Slot::LtManus) + 0.2f);
  CHECK(std::abs(lowestOf(*rear.state, Slot::LtPes) - lowestOf(*e.state, Slot::LtPes)) < 0.1f);
  auto reach = [&](PosePreset preset) {
    const Pose pose = applyPosePreset(preset, e.rig.rig, e.plan, {});
    // The wing poses touch only the wings.
    for (const auto& [name, turn] : pose) CHECK(isExtraSlot(e.rig.rig.joints[std::size_t(e.rig.rig.find(name))].slot));
    const PosedCreature p = poseCreature(e.rig, e.state, pose);
    float x = 0;
    for (const glm::vec3& v : p.state->part(Slot::LtManus2)->skin.positions) x = std::max(x, v.x);
    return x;
  };
  const float spread = reach(PosePreset::WingsSpread), folded = reach(PosePreset::WingsFolded);
  CHECK(spread > 2.0f * folded);
  // A wing pose after a walk keeps the walk.
  const Pose walk = applyPosePreset(PosePreset::Walk, e.rig.rig, e.plan, {});
  const Pose both = applyPosePreset(PosePreset::WingsSpread, e.rig.rig, e.plan, walk);
  for (const auto& [name, turn] : walk) CHECK(both.at(name) == turn);
  CHECK(both.size() > walk.size());
}
