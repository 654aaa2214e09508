// Every joint holds in the final state, not only when its connection ran (issue 10, defect 3):
// a later connection that moves a part must not open an earlier joint of it, and the check is
// measured on the final state (JointCheck), and independently on the bones themselves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include <glm/geometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/bone_names.h"
#include "io/library.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

Document dogParts(std::initializer_list<Slot> slots) {
  Document d;
  for (Slot s : slots) d.parts.push_back({s, "dog"});
  return d;
}

void requireAllHold(const Evaluation& ev) {
  REQUIRE(ev.state);
  REQUIRE_FALSE(ev.joints.empty());
  for (const JointCheck& j : ev.joints) {
    INFO("connections[" << j.connection << "] " << j.name << ": made " << j.made << " m, now " << j.now << " m");
    CHECK(j.holds);
  }
}

// The distance, in the final state, between a chest bone's joint and a neck bone's joint found
// by name (an independent look at the spine's junction, not through the probes).
float jointDistance(const CreatureState& st, Slot a, const std::string& boneA, const std::string& jointA, Slot b,
                    const std::string& boneB, const std::string& jointB) {
  const BoneState* x = st.part(a)->findBone(boneA);
  const BoneState* y = st.part(b)->findBone(boneB);
  REQUIRE(x);
  REQUIRE(y);
  return glm::length(x->joint(jointA) - y->joint(jointB));
}

// The highest-numbered bone of a series in a part (the neck's last cervical).
std::string lastOf(const PartState& p, BoneBase base) {
  std::string best;
  int index = -1;
  for (const BoneState& b : p.bones)
    if (auto n = parseBoneName(b.name); n && n->base == base && n->index > index) index = n->index, best = b.name;
  return best;
}
}  // namespace

TEST_CASE("the chest connecting to an arm after the neck and abdomen connected to it keeps their joints",
          "[joints][animals]") {
  Document d = dogParts({Slot::Chest, Slot::Neck, Slot::Abdomen, Slot::LtUpperArm});
  d.find(Slot::LtUpperArm)->translate = {0.06f, -0.05f, 0.04f};  // the chest must reach for it
  d.connections = {{Slot::Neck, Slot::Chest}, {Slot::Abdomen, Slot::Chest}, {Slot::Chest, Slot::LtUpperArm}};
  Evaluation before = evaluate(lib(), Document{d.parts, {d.connections[0], d.connections[1]}, {}});
  Evaluation ev = evaluate(lib(), d);
  requireAllHold(ev);
  // C7-T1 as before the chest moved (it was 5 cm apart).
  auto c7t1 = [](const CreatureState& st) {
    return jointDistance(st, Slot::Neck, lastOf(*st.part(Slot::Neck), BoneBase::Cervical), "mid", Slot::Chest,
                         "Thoracic01", "mid");
  };
  const float atRest = c7t1(*before.state);
  const float now = c7t1(*ev.state);
  CHECK(now == Approx(atRest).margin(1e-3f));
}

TEST_CASE("an asymmetric pair keeps both sides' joints: the second arm does not open the first shoulder",
          "[joints][animals]") {
  Document d = dogParts({Slot::Chest, Slot::LtUpperArm, Slot::RtUpperArm});
  d.find(Slot::LtUpperArm)->translate = {0.05f, -0.03f, 0.06f};
  d.find(Slot::RtUpperArm)->translate = {-0.02f, 0.02f, -0.05f};
  d.connections = {{Slot::Chest, Slot::LtUpperArm}, {Slot::Chest, Slot::RtUpperArm}};
  Evaluation ev = evaluate(lib(), d);
  requireAllHold(ev);
  for (Slot s : {Slot::LtUpperArm, Slot::RtUpperArm}) {
    const std::string side(sideName(slotSide(s)));
    const Locator* connect = ev.state->part(s)->findLocator(side + "Humerus/" + side + "Scapula/connect");
    REQUIRE(connect);
    const BoneState* scapula = ev.state->part(Slot::Chest)->findBone(side + "Scapula");
    REQUIRE(scapula);
    CHECK(glm::length(scapula->joint("glenoid") - connect->position) < 1e-3f);
  }
}

TEST_CASE("an asymmetric pair of thighs keeps both hips", "[joints][animals]") {
  Document d = dogParts({Slot::Abdomen, Slot::LtThigh, Slot::RtThigh});
  d.find(Slot::LtThigh)->translate = {0.04f, -0.04f, 0.05f};
  d.find(Slot::RtThigh)->translate = {-0.03f, 0.03f, -0.04f};
  d.connections = {{Slot::Abdomen, Slot::LtThigh}, {Slot::Abdomen, Slot::RtThigh}};
  requireAllHold(evaluate(lib(), d));
}

TEST_CASE("a whole dog moved apart holds every joint whatever order its connections come in",
          "[joints][animals][random]") {
  Document d;
  for (Slot s : allSlots()) {
    PartPlacement p{s, "dog"};
    if (s != Slot::Chest) p.translate = {0.0f, -0.01f, 0.02f};
    d.parts.push_back(p);
  }
  for (Slot s : allSlots())
    if (auto prox = proximalSlot(s)) d.connections.push_back({s, *prox});
  std::mt19937 rng(99);
  for (int trial = 0; trial < 6; ++trial) {
    std::shuffle(d.connections.begin(), d.connections.end(), rng);
    INFO("trial " << trial);
    requireAllHold(evaluate(lib(), d));
  }
}
