// The rig (engine/rig/): its joint hierarchy, skin weights and linear blend skinning on every
// built-in animal and the example chimeras, the invariants an artist posing the export relies on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <map>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "engine/creature/evaluate.h"
#include "engine/rig/joints.h"
#include "engine/rig/skin_weights.h"
#include "engine/rig/skinning.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"

using namespace bm;

namespace {

const Library& rigLib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

// Every part of one animal where it sits, each connected to the part it hangs from.
Document wholeAnimal(const std::string& animal) {
  Document d;
  for (Slot s : allSlots())
    if (rigLib().part(animal, s)) d.parts.push_back({s, animal});
  for (const PartPlacement& p : d.parts)
    if (auto up = proximalSlot(p.slot); up && rigLib().part(animal, *up)) d.connections.push_back({p.slot, *up});
  return d;
}

struct Case {
  std::string name;
  std::shared_ptr<const CreatureState> state;
};

std::vector<Case> cases() {
  static std::vector<Case> all = [] {
    std::vector<Case> c;
    // Every example chimera (assets/examples/*.beast.json), in name order.
    std::vector<std::filesystem::path> examples;
    for (const auto& e : std::filesystem::directory_iterator(std::string(BM_ASSETS_DIR) + "/../examples"))
      if (e.path().string().size() > 11 && e.path().string().substr(e.path().string().size() - 11) == ".beast.json")
        examples.push_back(e.path());
    std::sort(examples.begin(), examples.end());
    REQUIRE(examples.size() >= 3);
    // A dog with an eagle's wings on its back (the extra forelimb pair).
    examples.push_back(std::string(BM_ASSETS_DIR) + "/../../tests/data/documents/winged_dog.beast.json");
    for (const auto& file : examples) {
      io::LoadedDocument ld = io::loadDocument(file);
      INFO(file.string());
      REQUIRE(ld.problems.empty());
      Evaluation ev = evaluate(rigLib(), ld.document, {}, &skinStage);
      REQUIRE(ev.state);
      c.push_back({file.filename().string(), ev.state});
    }
    for (const Animal& a : rigLib().animals) {
      Evaluation ev = evaluate(rigLib(), wholeAnimal(a.info.id), {}, &skinStage);
      REQUIRE(ev.state);
      c.push_back({a.info.id, ev.state});
    }
    return c;
  }();
  return all;
}

std::uint32_t bit(Slot s) { return 1u << unsigned(s); }

constexpr std::uint32_t kLeftLeg = (1u << unsigned(Slot::LtThigh)) | (1u << unsigned(Slot::LtLowerLeg)) | (1u << unsigned(Slot::LtPes));

void checkHierarchy(const CreatureState& state, const Rig& rig, RigNaming naming) {
  REQUIRE(rig.ok());
  REQUIRE(!rig.joints.empty());
  std::set<std::string> names;
  int roots = 0;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const RigJoint& r = rig.joints[j];
    INFO(r.name);
    CHECK(validJointName(r.name, naming));
    CHECK(names.insert(r.name).second);
    CHECK(r.parent < int(j));
    roots += r.parent < 0 ? 1 : 0;
    CHECK(std::isfinite(r.length));
    // The rest frame is rigid with +Y along the bone.
    const glm::mat3 m(r.rest);
    CHECK(std::fabs(glm::determinant(m) - 1.0f) < 1e-4f);
    if (r.length > 1e-4f) CHECK(glm::length(glm::vec3(r.rest[1]) - (r.tail - r.head) / r.length) < 1e-4f);
  }
  CHECK(roots == 1);
  std::size_t bones = 0;
  for (Slot s : allPartSlots())
    if (const PartState* p = state.part(s)) bones += p->bones.size();
  CHECK(rig.bones.size() == bones);
}

// A limb chain: fore or hind, side and instance (the extra pair is a chain of its own); -1 for a
// centre slot.
int chainOf(Slot s) {
  if (slotSide(s) == Side::Center) return -1;
  const Region r = slotRegion(s);
  const bool fore = r == Region::UpperArm || r == Region::Forearm || r == Region::Manus;
  return (fore ? 0 : 1) + 2 * (slotSide(s) == Side::Left ? 0 : 1) + 4 * slotInstance(s);
}

// A vertex of one limb only weighs on that limb's joints and the body's (no bleeding between
// limbs: the left leg's skin on the right leg, a wing's on the foreleg).
void checkLimbs(const Rig& rig, const std::vector<std::uint32_t>& slots, const SkinWeights& w) {
  for (std::size_t v = 0; v < w.vertices.size(); ++v) {
    int chain = -2;
    for (Slot s : allPartSlots())
      if (slots[v] & bit(s)) chain = chain == -2 || chain == chainOf(s) ? chainOf(s) : -1;
    if (chain < 0) continue;
    for (int k = 0; k < w.vertices[v].count; ++k) {
      const RigJoint& j = rig.joints[w.vertices[v].joint[std::size_t(k)]];
      INFO("vertex " << v << " of one limb weighs on " << j.name);
      CHECK((chainOf(j.slot) == chain || chainOf(j.slot) == -1));
    }
  }
}

void checkWeights(const Rig& rig, const MergedSurface& skin, const SkinWeights& w) {
  REQUIRE(w.ok());
  REQUIRE(w.vertices.size() == skin.mesh.positions.size());
  const std::vector<std::uint32_t> slots = vertexSlots(skin);
  std::uint32_t forbidden = bit(Slot::RtThigh) | bit(Slot::RtLowerLeg) | bit(Slot::RtPes) | bit(Slot::Head);
  int leftLeg = 0;
  for (std::size_t v = 0; v < w.vertices.size(); ++v) {
    const VertexWeights& vw = w.vertices[v];
    INFO("vertex " << v);
    REQUIRE(vw.count >= 1);
    REQUIRE(vw.count <= kMaxInfluences);
    double sum = 0;
    std::set<int> used;
    for (int k = 0; k < vw.count; ++k) {
      CHECK(std::isfinite(vw.weight[std::size_t(k)]));
      CHECK(vw.weight[std::size_t(k)] > 0.0f);
      CHECK(vw.joint[std::size_t(k)] < rig.joints.size());
      CHECK(used.insert(vw.joint[std::size_t(k)]).second);
      sum += vw.weight[std::size_t(k)];
    }
    CHECK(std::fabs(sum - 1.0) < 1e-6);
    if (slots[v] && (slots[v] & ~kLeftLeg) == 0) {
      ++leftLeg;
      for (int k = 0; k < vw.count; ++k) {
        const RigJoint& j = rig.joints[vw.joint[std::size_t(k)]];
        INFO("left leg vertex weighs on " << j.name);
        CHECK((bit(j.slot) & forbidden) == 0);
      }
    }
  }
  if (rig.find("LtThigh_Femur") >= 0) CHECK(leftLeg > 0);
  checkLimbs(rig, slots, w);
}

// The largest change of any joint's weight along any edge of the skin. Nearest-bone weights jump
// by 1 wherever two bones meet; weights that blend never hand a vertex from one joint to another
// within one edge (on these cages the largest jumps, 0.6-0.9, are between neighbouring toes and at
// the shoulder, where the bones sit closest under the skin).
// A helper joint's weight (joints.h) counts half for its joint and half for its parent, as the heat
// gave it before the helper took the blend: the helper gathers a blend that may end within an edge
// where a thumb meets the forearm, which is no jump in how the skin moves.
std::map<int, float> heatWeights(const Rig& rig, const VertexWeights& w) {
  std::map<int, float> out;
  for (int k = 0; k < w.count; ++k) {
    const RigJoint& j = rig.joints[w.joint[std::size_t(k)]];
    if (!j.helper()) {
      out[w.joint[std::size_t(k)]] += w.weight[std::size_t(k)];
      continue;
    }
    out[j.halfOf] += 0.5f * w.weight[std::size_t(k)];
    out[j.parent] += 0.5f * w.weight[std::size_t(k)];
  }
  return out;
}

float largestEdgeJump(const Rig& rig, const MergedSurface& skin, const SkinWeights& w) {
  float worst = 0;
  for (const auto& q : skin.mesh.quads)
    for (std::size_t k = 0; k < 4; ++k) {
      const std::map<int, float> a = heatWeights(rig, w.vertices[q[k]]), b = heatWeights(rig, w.vertices[q[(k + 1) % 4]]);
      for (const auto& [j, x] : a) worst = std::max(worst, std::fabs(x - (b.count(j) ? b.at(j) : 0.0f)));
      for (const auto& [j, x] : b) worst = std::max(worst, std::fabs(x - (a.count(j) ? a.at(j) : 0.0f)));
    }
  return worst;
}

}  // namespace

TEST_CASE("every animal and example gets one rooted joint tree with valid, unique names", "[rig][examples]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    for (RigNaming naming : {RigNaming::Default, RigNaming::Rigify}) checkHierarchy(*c.state, buildRig(*c.state, naming), naming);
    if (c.state->part(Slot::LtUpperArm2)) {
      const Rig rig = buildRig(*c.state);
      const int wing = rig.find("LtUpperArm2_Humerus");
      REQUIRE(wing >= 0);
      CHECK(rig.joints[std::size_t(rig.joints[std::size_t(wing)].parent)].slot == Slot::Chest);
      // A bird's hand joint is its carpometacarpus, a mammal's (a bat's wing) the hand's own.
      CHECK((rig.find("LtManus2_Carpometacarpus") >= 0 || rig.find("LtManus2") >= 0));
    }
    const Rig rigify = buildRig(*c.state, RigNaming::Rigify);
    for (const char* n : {"spine", "spine.001", "thigh.L", "shin.L", "foot.L", "thigh.R", "upper_arm.L", "forearm.L", "hand.L"})
      if (c.state->part(Slot::Abdomen) && c.state->part(Slot::LtThigh) && c.state->part(Slot::LtUpperArm)) CHECK(rigify.find(n) >= 0);
  }
}

TEST_CASE("skin weights: at most four joints a vertex, summing to 1, blending along every edge, no left-leg skin on the right leg or head",
          "[rig][examples]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const Rig rig = buildRig(*c.state);
    const MergedSurface skin = mergeCreature(*c.state);
    REQUIRE(skin.ok());
    const auto t0 = std::chrono::steady_clock::now();
    const SkinWeights w = computeSkinWeights(rig, skin);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    CHECK(ms < 1000.0);
    checkWeights(rig, skin, w);
    CHECK(largestEdgeJump(rig, skin, w) < 0.95f);
    // Deterministic: the same weights, bit for bit.
    const SkinWeights again = computeSkinWeights(rig, skin);
    for (std::size_t v = 0; v < w.vertices.size(); ++v) {
      CHECK(w.vertices[v].joint == again.vertices[v].joint);
      CHECK(w.vertices[v].weight == again.vertices[v].weight);
    }
  }
}

TEST_CASE("our own linear blend skinning: the rest pose gives the skin back; a turned left thigh moves only the left leg",
          "[rig][examples]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const Rig rig = buildRig(*c.state);
    const MergedSurface skin = mergeCreature(*c.state);
    const SkinWeights w = computeSkinWeights(rig, skin);
    REQUIRE(w.ok());
    std::vector<JointPose> pose = restPose(rig);
    const std::vector<glm::mat4> ibm = inverseBindMatrices(rig);
    const std::vector<glm::vec3> rest = skinPositions(skin.mesh.positions, w, globalTransforms(rig, pose), ibm);
    float worst = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) worst = std::max(worst, glm::length(rest[v] - skin.mesh.positions[v]));
    CHECK(worst < 1e-5f);

    const int thigh = rig.find("LtThigh_Femur");
    if (thigh < 0) continue;
    pose[std::size_t(thigh)].rotation = pose[std::size_t(thigh)].rotation * glm::angleAxis(glm::radians(30.0f), glm::vec3(1, 0, 0));
    const std::vector<glm::vec3> posed = skinPositions(skin.mesh.positions, w, globalTransforms(rig, pose), ibm);
    const std::vector<std::uint32_t> slots = vertexSlots(skin);
    const std::uint32_t still = bit(Slot::Head) | bit(Slot::Tail) | bit(Slot::RtThigh) | bit(Slot::RtLowerLeg) |
                                bit(Slot::RtPes) | bit(Slot::LtUpperArm) | bit(Slot::RtUpperArm) | bit(Slot::LtManus) |
                                bit(Slot::RtManus) | bit(Slot::LtForearm) | bit(Slot::RtForearm);
    float stillMoved = 0, footMoved = 1e30f;
    for (std::size_t v = 0; v < posed.size(); ++v) {
      const float d = glm::length(posed[v] - skin.mesh.positions[v]);
      if (slots[v] && (slots[v] & ~still) == 0) stillMoved = std::max(stillMoved, d);
      if (slots[v] == bit(Slot::LtPes) || slots[v] == bit(Slot::LtLowerLeg)) footMoved = std::min(footMoved, d);
    }
    CHECK(stillMoved < 1e-5f);
    CHECK(footMoved > 0.01f);
  }
}


TEST_CASE("skin weights of the smooth surface: the cage's carried through the levels, with the same invariants",
          "[rig][examples]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const Rig rig = buildRig(*c.state);
    const MergedSurface cage = mergeCreature(*c.state);
    const int levels = c.name == "griffin.beast.json" ? 2 : 1;
    ExportSurfaceOptions o;
    o.smoothLevels = levels;
    o.uvs = false;
    const ExportSurface smooth = exportSurface(cage, o);
    REQUIRE(smooth.ok());
    const SkinWeights w = smoothSkinWeights(rig, cage, levels);
    checkWeights(rig, smooth.surface, w);
    const std::vector<glm::vec3> rest = skinPositions(smooth.surface.mesh.positions, w,
                                                      globalTransforms(rig, restPose(rig)), inverseBindMatrices(rig));
    float worst = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) worst = std::max(worst, glm::length(rest[v] - smooth.surface.mesh.positions[v]));
    CHECK(worst < 1e-5f);
    // The cage's own vertices keep the cage's weights.
    const SkinWeights onCage = computeSkinWeights(rig, cage);
    for (std::size_t v = 0; v < cage.mesh.positions.size(); ++v) CHECK(w.vertices[v].joint == onCage.vertices[v].joint);
  }
}
