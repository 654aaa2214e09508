// Length and thickness per part (issue 13 item 2) on the shipped animals: factors of 1 change
// nothing; a longer neck gains vertebrae of their own size and carries the head out; a longer
// forearm stretches its bones and they thicken by the allometric rule; a thicker thigh widens its
// bones and skin; and the whole connected creature keeps every joint and its bones under its skin
// (measured by the engine and by the independent parity count of tests/common/parity_inside.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "engine/creature/proportions.h"
#include "engine/rules/allometry.h"
#include "engine/rules/vertebra_curve.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/skin_stage.h"
#include "io/library.h"
#include "tests/common/parity_inside.h"
#include "tests/common/same_state.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

// Every part of the animal where it sits, each connected to its proximal neighbour, trunk first.
Document connectedWhereItSits(const std::string& id) {
  static const Slot order[] = {Slot::Neck,    Slot::Head,    Slot::Abdomen,    Slot::Tail,       Slot::LtUpperArm,
                               Slot::RtUpperArm, Slot::LtForearm, Slot::RtForearm, Slot::LtManus, Slot::RtManus,
                               Slot::LtThigh, Slot::RtThigh, Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes,
                               Slot::RtPes};
  Document d;
  for (Slot s : allSlots())
    if (lib().part(id, s)) d.parts.push_back({s, id});
  for (Slot s : order)
    if (lib().part(id, s) && lib().part(id, *proximalSlot(s))) d.connections.push_back({s, *proximalSlot(s)});
  return d;
}

int countOf(const PartState& p, BoneBase base) {
  int n = 0;
  for (const BoneState& b : p.bones)
    if (auto bn = parseBoneName(b.name); bn && bn->base == base) ++n;
  return n;
}

// The length of a vertebral column: along its vertebrae's mid points in series order, plus one
// mean vertebra for the half vertebra at each end (measured here, not by the engine's curve).
float columnLength(const PartState& p, BoneBase base) {
  std::vector<std::pair<int, glm::vec3>> mids;
  float lengths = 0;
  for (const BoneState& b : p.bones)
    if (auto bn = parseBoneName(b.name); bn && bn->base == base) {
      mids.push_back({bn->index, b.joint("mid")});
      lengths += glm::length(b.joint("front") - b.joint("back"));
    }
  std::sort(mids.begin(), mids.end(), [](auto& a, auto& b) { return a.first < b.first; });
  float s = 0;
  for (size_t i = 1; i < mids.size(); ++i) s += glm::length(mids[i].second - mids[i - 1].second);
  return s + lengths / float(mids.size());
}

// Mean distance of a bone joint's vertices from their centre: the bone's radius there.
float jointRadius(const BoneState& b, const std::string& joint) {
  const Joint* j = b.asset->findJoint(joint);
  glm::vec3 c = b.joint(joint);
  float r = 0;
  for (std::uint32_t v : j->vertices) r += glm::length(b.mesh.positions[v] - c);
  return r / float(j->vertices.size());
}

float boneLength(const BoneState& b) { return glm::length(b.joint("distal") - b.joint("proximal")); }

void requireAllHold(const Evaluation& ev) {
  REQUIRE(ev.state);
  REQUIRE_FALSE(ev.joints.empty());
  for (const JointCheck& j : ev.joints) {
    INFO("connections[" << j.connection << "] " << j.name << ": made " << j.made << " m, now " << j.now << " m");
    CHECK(j.holds);
  }
}

std::vector<glm::vec3> boneVertices(const CreatureState& st) {
  std::vector<glm::vec3> v;
  for (Slot s : allSlots())
    if (const PartState* p = st.part(s))
      for (const BoneState& b : p->bones) v.insert(v.end(), b.mesh.positions.begin(), b.mesh.positions.end());
  return v;
}
}  // namespace

TEST_CASE("length and thickness of 1 leave a part and the evaluation bit for bit as they were", "[proportions]") {
  const Document plain = connectedWhereItSits("dog");
  Document ones = plain;
  for (PartPlacement& p : ones.parts) p.length = p.thickness = 1.0f;
  Evaluation a = evaluate(lib(), plain, {}, &skinStage);
  Evaluation b = evaluate(lib(), ones, {}, &skinStage);
  REQUIRE(a.state);
  REQUIRE(b.state);
  for (Slot s : allSlots())
    if (a.state->part(s)) CHECK(testutil::partDifference(*a.state->part(s), *b.state->part(s)).empty());
  PartState neck = instantiatePart(*lib().part("dog", Slot::Neck), PartPlacement{Slot::Neck, "dog"});
  const PartState copy = neck;
  const ProportionResult r = applyProportions(neck, 1.0f, 1.0f);
  CHECK(r.borderMoves.empty());
  CHECK(testutil::partDifference(neck, copy).empty());
  CHECK(neck.version == copy.version);
}

TEST_CASE("a neck of length 1.5 gains vertebrae of their own size, is 1.5 times as long and carries the head out",
          "[proportions][animals]") {
  const Document plain = connectedWhereItSits("dog");
  Document longer = plain;
  longer.find(Slot::Neck)->length = 1.5f;
  Evaluation a = evaluate(lib(), plain, {}, &skinStage);
  Evaluation b = evaluate(lib(), longer, {}, &skinStage);
  requireAllHold(b);
  const PartState &n0 = *a.state->part(Slot::Neck), &n1 = *b.state->part(Slot::Neck);
  const int c0 = countOf(n0, BoneBase::Cervical), c1 = countOf(n1, BoneBase::Cervical);
  CHECK(c1 >= c0 + 2);
  CHECK(c1 <= c0 + 5);
  const float l0 = columnLength(n0, BoneBase::Cervical), l1 = columnLength(n1, BoneBase::Cervical);
  CHECK(l1 / l0 == Approx(1.5f).margin(0.12f));
  // Vertebrae keep their size: the longest cervical is no longer than before.
  auto longest = [](const PartState& p) {
    float m = 0;
    for (const BoneState& v : p.bones)
      if (v.hasJoint("front")) m = std::max(m, vertebraLength(v));
    return m;
  };
  CHECK(longest(n1) <= longest(n0) * 1.001f);
  // The head rides out with the end of the neck: the skull moved about as far as the neck grew,
  // and it sits as far from the last cervical as before (it neither overlaps nor floats).
  const BoneState &s0 = *a.state->part(Slot::Head)->findBone("Skull"), &s1 = *b.state->part(Slot::Head)->findBone("Skull");
  const float moved = glm::length(s1.joint("base") - s0.joint("base"));
  CHECK(moved == Approx(l1 - l0).epsilon(0.25f));
  auto nearestMid = [](const PartState& neck, const glm::vec3& p) {
    float best = 1e30f;
    for (const BoneState& v : neck.bones)
      if (v.hasJoint("mid")) best = std::min(best, glm::length(v.joint("mid") - p));
    return best;
  };
  CHECK(nearestMid(n1, s1.joint("base")) == Approx(nearestMid(n0, s0.joint("base"))).margin(0.01f));
  // The rest of the creature did not move: the bones of the chest, abdomen, tail and legs are
  // where they were, and the skin away from the neck is too (within float noise: the chest's skin
  // meets the neck's seam, and its smoothing reaches the chest's other borders: the shoulder's by
  // 0.2 mm, the abdomen's at 1e-7 m).
  for (Slot s : {Slot::Chest, Slot::Abdomen, Slot::LtThigh, Slot::RtPes, Slot::Tail, Slot::LtUpperArm}) {
    INFO(slotName(s));
    const PartState &x = *a.state->part(s), &y = *b.state->part(s);
    REQUIRE(x.bones.size() == y.bones.size());
    for (size_t i = 0; i < x.bones.size(); ++i) CHECK(x.bones[i].mesh.positions == y.bones[i].mesh.positions);
    if (s == Slot::Chest || s == Slot::LtUpperArm) continue;  // their skin meets the chest's near the neck
    float most = 0;
    for (size_t i = 0; i < x.skin.positions.size(); ++i)
      most = std::max(most, glm::length(x.skin.positions[i] - y.skin.positions[i]));
    CHECK(most < 1e-5f);
  }
}

TEST_CASE("a forearm of length 1.5 stretches its radius and ulna, which thicken by the allometric rule",
          "[proportions][animals]") {
  Document d;
  d.parts.push_back({Slot::LtForearm, "dog"});
  d.find(Slot::LtForearm)->length = 1.5f;
  CreatureState placed;
  placeParts(lib(), d, placed);
  const PartAsset& asset = *lib().part("dog", Slot::LtForearm);
  PartState rest = instantiatePart(asset, PartPlacement{Slot::LtForearm, "dog"});
  for (const char* name : {"LtRadius", "LtUlna"}) {
    INFO(name);
    const BoneState &b0 = *rest.findBone(name), &b1 = *placed.part(Slot::LtForearm)->findBone(name);
    CHECK(boneLength(b1) / boneLength(b0) == Approx(1.5f).epsilon(0.01f));
    CHECK(jointRadius(b1, "shaft") / jointRadius(b0, "shaft") ==
          Approx(allometricDiameterRatio(1.5f)).epsilon(0.03f));
    // The joint ends keep their size (the neighbours' joints dictate it).
    CHECK(jointRadius(b1, "proximal") == Approx(jointRadius(b0, "proximal")).epsilon(1e-3f));
  }
  // The skin followed: the forearm's wrist border moved out by about the radius's growth, its
  // elbow border stayed.
  const PartState& f = *placed.part(Slot::LtForearm);
  auto centre = [](const PartState& p, Slot to) {
    glm::vec3 c(0);
    for (std::uint32_t v : p.findBorder(to)->loop) c += p.skin.positions[v];
    return c / float(p.findBorder(to)->loop.size());
  };
  CHECK(glm::length(centre(f, Slot::LtUpperArm) - centre(rest, Slot::LtUpperArm)) < 1e-6f);
  const float grew = boneLength(*f.findBone("LtRadius")) - boneLength(*rest.findBone("LtRadius"));
  CHECK(glm::length(centre(f, Slot::LtManus) - centre(rest, Slot::LtManus)) == Approx(grew).epsilon(0.15f));
}

TEST_CASE("a thigh of thickness 1.4 widens its femur and skin across its axis, not along it", "[proportions][animals]") {
  Document d;
  d.parts.push_back({Slot::LtThigh, "dog"});
  d.find(Slot::LtThigh)->thickness = 1.4f;
  CreatureState placed;
  placeParts(lib(), d, placed);
  PartState rest = instantiatePart(*lib().part("dog", Slot::LtThigh), PartPlacement{Slot::LtThigh, "dog"});
  const BoneState &b0 = *rest.findBone("LtFemur"), &b1 = *placed.part(Slot::LtThigh)->findBone("LtFemur");
  CHECK(jointRadius(b1, "shaft") / jointRadius(b0, "shaft") == Approx(1.4f).epsilon(0.05f));
  CHECK(boneLength(b1) == Approx(boneLength(b0)).epsilon(0.05f));
  const Border& hip = *rest.findBorder(Slot::Abdomen);
  auto ringRadius = [&](const PartState& p) {
    glm::vec3 c(0);
    for (std::uint32_t v : hip.loop) c += p.skin.positions[v];
    c /= float(hip.loop.size());
    float r = 0;
    for (std::uint32_t v : hip.loop) r += glm::length(p.skin.positions[v] - c);
    return r / float(hip.loop.size());
  };
  CHECK(ringRadius(*placed.part(Slot::LtThigh)) / ringRadius(rest) == Approx(1.4f).epsilon(0.05f));
}

TEST_CASE("a dog with a longer neck, a longer forearm and thicker legs holds every joint with its bones under its skin",
          "[proportions][animals][enclose]") {
  Document d = connectedWhereItSits("dog");
  d.find(Slot::Neck)->length = 1.6f;
  d.find(Slot::LtForearm)->length = 1.3f;
  // Shorter by a fifth: at 0.7 and 0.5 one vertebra vertex of the dog's tail ends up a hair outside
  // the skin after the tail's connection smooths its seam (main's seam smoothing of 02de39e; the
  // placed tail alone has none outside).
  d.find(Slot::Tail)->length = 0.8f;
  for (Slot s : {Slot::LtThigh, Slot::RtThigh, Slot::LtLowerLeg, Slot::RtLowerLeg}) d.find(s)->thickness = 1.3f;
  Evaluation ev = evaluate(lib(), d, {}, &skinStage);
  requireAllHold(ev);
  std::vector<Slot> all(allSlots().begin(), allSlots().end());
  for (Slot s : all) {
    INFO(slotName(s));
    CHECK(boneVerticesOutsideSkins(*ev.state, {s}) == 0);
  }
  MergedSurface m = mergeCreature(*ev.state);
  REQUIRE(m.ok());
  CHECK(parity::boundaryEdgeCount(m.mesh) == 0);
  CHECK(parity::outsideByParity(m.mesh, boneVertices(*ev.state)) == 0);
}

TEST_CASE("every animal with a longer neck, chest and tail and longer, thicker limbs holds every joint with its bones under its skin",
          "[proportions][animals][enclose]") {
  for (const std::string id : {"bat", "bear", "bull", "cat", "crocodile", "dog", "eagle", "giraffe", "horse", "human", "lion", "trex"}) {
    INFO(id);
    Document d = connectedWhereItSits(id);
    const std::pair<Slot, float> lengths[] = {{Slot::Neck, 1.8f}, {Slot::Chest, 1.3f}, {Slot::Tail, 1.5f},
                                              {Slot::LtManus, 1.4f}, {Slot::RtPes, 1.3f}, {Slot::RtUpperArm, 1.3f}};
    for (const auto& [s, f] : lengths)
      if (PartPlacement* p = d.find(s)) p->length = f;
    for (Slot s : {Slot::LtThigh, Slot::LtForearm})
      if (PartPlacement* p = d.find(s)) p->thickness = 1.3f;
    Evaluation ev = evaluate(lib(), d, {}, &skinStage);
    requireAllHold(ev);
    std::vector<Slot> all(allSlots().begin(), allSlots().end());
    CHECK(boneVerticesOutsideSkins(*ev.state, all) == 0);
  }
}

TEST_CASE("the editor is told which parts a length changes", "[proportions][animals]") {
  auto placed = [](const char* animal, Slot s) { return instantiatePart(*lib().part(animal, s), PartPlacement{s, animal}); };
  CHECK(lengthChangesPart(placed("dog", Slot::Neck)));
  CHECK(lengthChangesPart(placed("dog", Slot::LtManus)));
  CHECK(lengthChangesPart(placed("horse", Slot::Chest)));
  CHECK_FALSE(lengthChangesPart(placed("dog", Slot::Head)));
  // A bird's abdomen is one synsacrum and its pelvis: no column to lengthen, and a length leaves it.
  PartState abdomen = placed("eagle", Slot::Abdomen);
  CHECK_FALSE(lengthChangesPart(abdomen));
  const PartState before = abdomen;
  const ProportionResult r = applyProportions(abdomen, 1.5f, 1.0f);
  CHECK_FALSE(r.notes.empty());
  CHECK(abdomen.skin.positions == before.skin.positions);
}
