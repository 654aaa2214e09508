// Skin weights (engine/rig/skin_weights.h) on a synthetic leg: a round tube along -Y, its upper
// half the thigh's skin over a femur, its lower half the lower leg's over a tibia. Bone heat must
// give every ring one set of weights (the method sees the surface, not the vertex order), hand
// the femur's weight over to the tibia steadily down the tube, across the seam, over more than one
// ring, and leave each bone alone far from the knee.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <glm/gtc/quaternion.hpp>

#include "engine/rig/joints.h"
#include "engine/rig/pose.h"
#include "engine/rig/skin_weights.h"
#include "engine/rig/skinning.h"
#include "engine/skin/subdivide.h"

using namespace bm;

namespace {

constexpr int kAround = 12, kRings = 21;  // ring 10 is the knee's seam
constexpr float kRadius = 0.08f, kLength = 1.0f;

struct Leg {
  Bone femurAsset, tibiaAsset;
  CreatureState state;
  MergedSurface skin;
};

BoneState bone(Bone& asset, const char* name, float top, float bottom) {
  asset.name = name;
  asset.joints = {{"proximal", {0}}, {"distal", {1}}};
  BoneState b;
  b.name = name;
  b.asset = &asset;
  b.mesh.positions = {{0, top, 0}, {0, bottom, 0}};
  return b;
}

std::unique_ptr<Leg> leg() {
  auto l = std::make_unique<Leg>();
  auto thigh = std::make_shared<PartState>();
  thigh->slot = Slot::LtThigh;
  thigh->bones.push_back(bone(l->femurAsset, "LtFemur", 0, -kLength / 2));
  auto shin = std::make_shared<PartState>();
  shin->slot = Slot::LtLowerLeg;
  shin->bones.push_back(bone(l->tibiaAsset, "LtTibia", -kLength / 2, -kLength));
  l->state.parts[std::size_t(Slot::LtThigh)] = thigh;
  l->state.parts[std::size_t(Slot::LtLowerLeg)] = shin;
  QuadMesh& m = l->skin.mesh;
  for (int r = 0; r < kRings; ++r)
    for (int a = 0; a < kAround; ++a) {
      const float t = 2 * 3.14159265f * float(a) / kAround;
      m.positions.push_back({kRadius * std::cos(t), -kLength * float(r) / (kRings - 1), kRadius * std::sin(t)});
    }
  auto at = [](int r, int a) { return std::uint32_t(r * kAround + (a % kAround)); };
  for (int r = 0; r + 1 < kRings; ++r)
    for (int a = 0; a < kAround; ++a) m.quads.push_back({at(r, a), at(r + 1, a), at(r + 1, a + 1), at(r, a + 1)});
  const std::uint32_t half = std::uint32_t((kRings - 1) / 2 * kAround);
  l->skin.groups = {{"LtThigh", 0, half}, {"LtLowerLeg", half, std::uint32_t(m.quads.size()) - half}};
  return l;
}

float weightOn(const VertexWeights& w, int joint) {
  for (int k = 0; k < w.count; ++k)
    if (w.joint[std::size_t(k)] == joint) return w.weight[std::size_t(k)];
  return 0.0f;
}

}  // namespace

TEST_CASE("skin weights on a leg: one weight per ring, handed from femur to tibia smoothly across the knee", "[rig]") {
  const auto l = leg();
  const Rig rig = buildRig(l->state);
  REQUIRE(rig.ok());
  // The femur, the tibia, and the knee's helper joint after them (joints.h, "Helper joints").
  REQUIRE(rig.joints.size() == 3);
  const int femur = rig.find("LtThigh_Femur"), tibia = rig.find("LtLowerLeg_Tibia"), knee = rig.find("LtLowerLeg_Tibia_Half");
  REQUIRE(femur == 0);
  REQUIRE(tibia == 1);
  REQUIRE(knee == 2);
  CHECK(rig.joints[1].parent == 0);
  CHECK(rig.joints[2].parent == 0);
  CHECK(rig.joints[2].halfOf == 1);
  CHECK(rig.joints[2].rest == rig.joints[1].rest);
  const SkinWeights w = computeSkinWeights(rig, l->skin);
  REQUIRE(w.ok());
  float previous = 1.0f, kneeRing = 0;
  int blended = 0;
  for (int r = 0; r < kRings; ++r) {
    INFO("ring " << r);
    const VertexWeights& first = w.vertices[std::size_t(r * kAround)];
    // The heat's blend: the helper's weight is half the femur's and half the tibia's.
    const float h = weightOn(first, knee), f = weightOn(first, femur) + h / 2, t = weightOn(first, tibia) + h / 2;
    for (int a = 1; a < kAround; ++a) CHECK(std::fabs(weightOn(w.vertices[std::size_t(r * kAround + a)], femur) - weightOn(first, femur)) < 1e-5f);
    CHECK(f <= previous + 1e-6f);
    CHECK(std::fabs(f + t - 1.0f) < 1e-6f);
    // The helper takes the blend: the smaller side twice over, so the middle of the knee turns with it alone.
    CHECK(std::fabs(h - 2 * std::min(f, t)) < 1e-5f);
    blended += f > 0.05f && f < 0.95f ? 1 : 0;
    if (r == (kRings - 1) / 2) kneeRing = f;
    previous = f;
  }
  CHECK(weightOn(w.vertices[0], femur) > 0.99f);
  CHECK(weightOn(w.vertices[std::size_t((kRings - 1) * kAround)], tibia) > 0.99f);
  CHECK(kneeRing > 0.3f);
  CHECK(kneeRing < 0.7f);
  CHECK(weightOn(w.vertices[std::size_t((kRings - 1) / 2 * kAround)], knee) > 0.6f);
  CHECK(blended >= 4);  // about two tube radii of blend; nearest-bone weights would blend none
}

TEST_CASE("a helper joint takes half its joint's turn, and keeps a bent knee round", "[rig]") {
  const auto l = leg();
  const Rig rig = buildRig(l->state);
  const SkinWeights w = computeSkinWeights(rig, l->skin);
  REQUIRE(w.ok());
  const Pose bent = {{"LtLowerLeg_Tibia", {-150, 0, 0}}};
  const std::vector<JointPose> local = posedLocals(rig, bent);
  const std::vector<JointPose> rest = restPose(rig);
  const glm::quat tibiaTurn = glm::inverse(rest[1].rotation) * local[1].rotation;
  const glm::quat kneeTurn = glm::inverse(rest[2].rotation) * local[2].rotation;
  CHECK(std::abs(glm::degrees(glm::angle(tibiaTurn)) - 150) < 1e-3f);
  CHECK(std::abs(glm::degrees(glm::angle(kneeTurn)) - 75) < 1e-3f);
  CHECK(std::abs(glm::dot(glm::axis(tibiaTurn), glm::axis(kneeTurn)) - 1) < 1e-5f);
  // A pose naming the helper changes nothing: it follows its joint.
  Pose named = bent;
  named["LtLowerLeg_Tibia_Half"] = {30, 0, 0};
  CHECK(posedLocals(rig, named)[2].rotation == local[2].rotation);
  // The knee ring's girth about the tibia's head: linear blend skinning with the femur and the tibia
  // alone would shrink it to about cos(75 degrees) = 0.26 of its radius; with the helper it keeps
  // about cos(37.5 degrees) = 0.79.
  const std::vector<glm::vec3> posed = skinPositions(l->skin.mesh.positions, w, globalTransforms(rig, local), inverseBindMatrices(rig));
  const glm::vec3 centre = rig.joints[1].head;
  const int ring = (kRings - 1) / 2;
  float restR = 0, posedR = 1e9f;
  glm::vec3 posedCentre(0);
  for (int a = 0; a < kAround; ++a) posedCentre += posed[std::size_t(ring * kAround + a)] / float(kAround);
  for (int a = 0; a < kAround; ++a) {
    restR = std::max(restR, glm::length(l->skin.mesh.positions[std::size_t(ring * kAround + a)] - centre));
    posedR = std::min(posedR, glm::length(posed[std::size_t(ring * kAround + a)] - posedCentre));
  }
  INFO("rest radius " << restR << ", posed " << posedR);
  CHECK(posedR > 0.5f * restR);
}

TEST_CASE("skin weights: a skin group that is not a slot, or an empty rig, is refused", "[rig]") {
  auto l = leg();
  const Rig rig = buildRig(l->state);
  l->skin.groups[0].name = "Wing";
  CHECK_THAT(computeSkinWeights(rig, l->skin).error, Catch::Contains("Wing"));
  CHECK_FALSE(computeSkinWeights(Rig{}, l->skin).ok());
  CHECK_THAT(buildRig(CreatureState{}).error, Catch::Contains("no bones"));
}

TEST_CASE("skin weights carried through a subdivision level: the cage's kept, edge and face points the means", "[rig]") {
  const auto l = leg();
  const Rig rig = buildRig(l->state);
  const SkinWeights cage = computeSkinWeights(rig, l->skin);
  const SkinWeights fine = subdivideWeights(l->skin.mesh, cage);
  REQUIRE(fine.ok());
  const QuadMesh child = subdivideCatmullClark(l->skin.mesh, 1, nullptr);
  REQUIRE(fine.vertices.size() == child.positions.size());
  const std::size_t v = l->skin.mesh.positions.size();
  for (std::size_t i = 0; i < v; ++i) CHECK(weightOn(fine.vertices[i], 0) == weightOn(cage.vertices[i], 0));
  // Quad 0's face point (the last F vertices are the face points, in quad order) is its corners' mean.
  const auto& q = l->skin.mesh.quads[0];
  float mean = 0;
  for (std::uint32_t c : q) mean += weightOn(cage.vertices[c], 0) / 4;
  CHECK(std::fabs(weightOn(fine.vertices[child.positions.size() - l->skin.mesh.quads.size()], 0) - mean) < 1e-5f);
  for (const VertexWeights& w : fine.vertices) {
    float sum = 0;
    for (int k = 0; k < w.count; ++k) sum += w.weight[std::size_t(k)];
    CHECK(std::fabs(sum - 1.0f) < 1e-6f);
  }
  // Wrong-sized weights are refused.
  SkinWeights bad = cage;
  bad.vertices.pop_back();
  CHECK_FALSE(subdivideWeights(l->skin.mesh, bad).ok());
}
