// Skin weights (engine/rig/skin_weights.h) on a synthetic leg: a round tube along -Y, its upper
// half the thigh's skin over a femur, its lower half the lower leg's over a tibia. Bone heat must
// give every ring one set of weights (the method sees the surface, not the vertex order), hand
// the femur's weight over to the tibia steadily down the tube, across the seam, over more than one
// ring, and leave each bone alone far from the knee.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "engine/rig/joints.h"
#include "engine/rig/skin_weights.h"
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
  REQUIRE(rig.joints.size() == 2);
  const int femur = rig.find("LtThigh_Femur"), tibia = rig.find("LtLowerLeg_Tibia");
  REQUIRE(femur == 0);
  REQUIRE(tibia == 1);
  CHECK(rig.joints[1].parent == 0);
  const SkinWeights w = computeSkinWeights(rig, l->skin);
  REQUIRE(w.ok());
  float previous = 1.0f;
  int blended = 0;
  for (int r = 0; r < kRings; ++r) {
    INFO("ring " << r);
    const float f = weightOn(w.vertices[std::size_t(r * kAround)], femur);
    for (int a = 1; a < kAround; ++a) CHECK(std::fabs(weightOn(w.vertices[std::size_t(r * kAround + a)], femur) - f) < 1e-5f);
    CHECK(f <= previous + 1e-6f);
    CHECK(std::fabs(f + weightOn(w.vertices[std::size_t(r * kAround)], tibia) - 1.0f) < 1e-6f);
    blended += f > 0.05f && f < 0.95f ? 1 : 0;
    previous = f;
  }
  CHECK(weightOn(w.vertices[0], femur) > 0.99f);
  CHECK(weightOn(w.vertices[std::size_t((kRings - 1) * kAround)], tibia) > 0.99f);
  const float knee = weightOn(w.vertices[std::size_t((kRings - 1) / 2 * kAround)], femur);
  CHECK(knee > 0.3f);
  CHECK(knee < 0.7f);
  CHECK(blended >= 4);  // about two tube radii of blend; nearest-bone weights would blend none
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
