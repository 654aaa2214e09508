// The bone rules on the shipped animals (assets/animals): what a user's first connections do.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "engine/rules/connect_bones.h"
#include "engine/rules/frames.h"
#include "engine/mesh_checks.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/common/parity_inside.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}
bool finite(const PartState& p) {
  for (const BoneState& b : p.bones)
    for (const glm::vec3& v : b.mesh.positions)
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  for (const glm::vec3& v : p.skin.positions)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  return true;
}
// Every part of the dog, each moved a little from where it sits and connected to its proximal
// neighbour (the head too: Head -> Neck, type 4).
Document wholeDogMovedApart() {
  Document d;
  for (Slot s : allSlots()) {
    if (!lib().part("dog", s)) continue;
    PartPlacement p{s, "dog"};
    if (s != Slot::Chest) p.translate = {0.0f, -0.01f, 0.02f};
    d.parts.push_back(p);
  }
  for (Slot s : {Slot::Neck, Slot::Head, Slot::Abdomen, Slot::Tail, Slot::LtUpperArm, Slot::RtUpperArm,
                 Slot::LtForearm, Slot::RtForearm, Slot::LtManus, Slot::RtManus, Slot::LtThigh, Slot::RtThigh,
                 Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes, Slot::RtPes})
    d.connections.push_back({s, *proximalSlot(s)});
  return d;
}
glm::vec3 centroid(const TriMesh& m) {
  glm::vec3 c(0);
  for (const glm::vec3& p : m.positions) c += p;
  return c / float(m.positions.size());
}
}  // namespace

TEST_CASE("chest -> upper arm: the scapula meets the humerus, the spine shifts only sagittally, the ribs widen",
          "[rules][animals][typeC][typeD]") {
  REQUIRE(lib().find("dog"));
  Document d;
  d.parts = {{Slot::Chest, "dog"}, {Slot::LtUpperArm, "dog"}};
  d.find(Slot::LtUpperArm)->translate = {0.05f, -0.03f, 0.02f};
  d.connections = {{Slot::Chest, Slot::LtUpperArm}};
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  INFO(st.notes.size());
  CHECK(st.largestJointGap < 1e-4f);
  const PartState& chest = *ev.state->part(Slot::Chest);
  const PartState& arm = *ev.state->part(Slot::LtUpperArm);
  REQUIRE(finite(chest));
  const Locator* connect = arm.findLocator("LtHumerus/LtScapula/connect");
  REQUIRE(connect);
  CHECK(glm::length(chest.findBone("LtScapula")->joint("glenoid") - connect->position) < 1e-4f);
  const PartAsset& rest = *lib().part("dog", Slot::Chest);
  glm::vec3 lateral = partLateralAxis(chest);
  bool sawVertebra = false, sawLeftRib = false;
  for (const BoneState& b : chest.bones) {
    auto n = parseBoneName(b.name);
    REQUIRE(n);
    const Bone* r = rest.findBone(b.name);
    REQUIRE(r);
    glm::vec3 delta = centroid(b.mesh) - centroid(r->mesh);
    if (n->base == BoneBase::Thoracic) {
      CHECK(std::fabs(glm::dot(delta, lateral)) < 1e-5f);  // type D: no sideways move
      CHECK(glm::length(delta) > 1e-3f);
      sawVertebra = true;
    }
    if (n->base == BoneBase::Rib && n->side == Side::Left) {
      CHECK(glm::dot(delta, lateral) > 1e-3f);  // type C: the left ribs widen towards the scapula
      sawLeftRib = true;
    }
    if (n->base == BoneBase::Rib && n->side == Side::Right) CHECK(std::fabs(glm::dot(delta, lateral)) < 1e-5f);
  }
  CHECK(sawVertebra);
  CHECK(sawLeftRib);
  // The in part is bit for bit what it is with no connection at all.
  Document placed = d;
  placed.connections.clear();
  Evaluation ev0 = evaluate(lib(), placed);
  const PartState& armRest = *ev0.state->part(Slot::LtUpperArm);
  REQUIRE(arm.bones.size() == armRest.bones.size());
  for (size_t i = 0; i < arm.bones.size(); ++i) CHECK(arm.bones[i].mesh.positions == armRest.bones[i].mesh.positions);
  CHECK(arm.skin.positions == armRest.skin.positions);
}

TEST_CASE("abdomen -> thigh: the pelvis meets the femur and stays centred on the sagittal plane",
          "[rules][animals][typeC]") {
  Document d;
  d.parts = {{Slot::Abdomen, "dog"}, {Slot::LtThigh, "dog"}};
  d.find(Slot::LtThigh)->translate = {0.04f, 0.02f, -0.03f};
  d.connections = {{Slot::Abdomen, Slot::LtThigh}};
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  const PartState& abd = *ev.state->part(Slot::Abdomen);
  REQUIRE(finite(abd));
  const BoneState* pelvis = abd.findBone("Pelvis");
  REQUIRE(pelvis);
  const PartState& thigh = *ev.state->part(Slot::LtThigh);
  glm::vec3 target = thigh.findLocator("LtFemur/Pelvis/connect") ? thigh.findLocator("LtFemur/Pelvis/connect")->position
                                                                   : thigh.findBone("LtFemur")->joint("proximal");
  CHECK(glm::length(pelvis->joint("LtAcetabulum") - target) < 1e-4f);
  glm::vec3 lateral = partLateralAxis(abd);
  const Bone* rest = lib().part("dog", Slot::Abdomen)->findBone("Pelvis");
  glm::vec3 c0 = rest->jointPosition(*rest->findJoint("centre"));
  // Sagittal move only; the one-sided widening drags the midline by under a millimetre.
  CHECK(std::fabs(glm::dot(pelvis->joint("centre") - c0, lateral)) < 1e-3f);
  // The right acetabulum has not moved sideways: only the left side widened.
  glm::vec3 r0 = rest->jointPosition(*rest->findJoint("RtAcetabulum"));
  CHECK(std::fabs(glm::dot(pelvis->joint("RtAcetabulum") - r0, lateral)) < 1e-4f);
}

namespace {
// The dog's manus connected to its forearm: the connection's stats, and the bounds of the
// manus bones after and at rest.
struct ManusResult {
  ConnectionStats stats;
  Aabb after, rest;
};
ManusResult connectDogManus(const Document& d) {
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  REQUIRE(finite(*ev.state->part(Slot::LtManus)));
  ManusResult r{ev.state->connections[0], {}, {}};
  for (const BoneState& x : ev.state->part(Slot::LtManus)->bones) r.after.extend(bounds(x.mesh.positions));
  for (const Bone& x : lib().part("dog", Slot::LtManus)->bones) r.rest.extend(bounds(x.mesh.positions));
  return r;
}
}  // namespace

TEST_CASE("manus -> forearm, the manus set lower: the special case reconnects every digit", "[rules][animals][manus]") {
  // The knuckles (the special case's start point) stay where the artist put them, 3 cm lower;
  // the wrist stays at the forearm, so the hand must grow to span the longer distance.
  Document d;
  d.parts = {{Slot::LtForearm, "dog"}, {Slot::LtManus, "dog"}};
  d.find(Slot::LtManus)->translate = {0, -0.03f, 0};
  d.connections = {{Slot::LtManus, Slot::LtForearm}};
  const ManusResult r = connectDogManus(d);
  CHECK(r.stats.largestJointGap < 1e-4f);
  CHECK(r.stats.bones.size() >= 5);  // roots and digit chains
  // The manus grew with the wrist: its bounds are larger than at rest.
  CHECK(glm::length(r.after.size()) > glm::length(r.rest.size()) * 1.05f);
}

TEST_CASE("manus -> a forearm scaled up in place: the hand moves down with the wrist, its shape kept",
          "[rules][animals][manus]") {
  Document d;
  d.parts = {{Slot::LtForearm, "dog"}, {Slot::LtManus, "dog"}};
  d.find(Slot::LtForearm)->scale = 1.5f;  // the wrist drops below where the knuckles were
  d.connections = {{Slot::LtManus, Slot::LtForearm}};
  const ManusResult r = connectDogManus(d);
  CHECK(r.stats.largestJointGap < 1e-4f);
  CHECK(glm::length(r.after.size()) == Approx(glm::length(r.rest.size())).epsilon(0.15));
  CHECK(r.after.centre().y < r.rest.centre().y - 0.05f);  // it went down with the wrist
}

TEST_CASE("a whole dog, every part connected to its proximal neighbour, stays finite and joined",
          "[rules][animals][creature]") {
  Document d = wholeDogMovedApart();
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  REQUIRE(ev.state->connections.size() == 16);
  for (Slot s : allSlots())
    if (const PartState* p = ev.state->part(s)) CHECK(finite(*p));
  for (const ConnectionStats& st : ev.state->connections) {
    INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
    CHECK(st.largestJointGap < 2e-3f);
    CHECK_FALSE(st.rules.empty());
  }
}

TEST_CASE("a whole dog with the skin stage: seams coincide, nothing is NaN", "[skin][animals][creature]") {
  Document d = wholeDogMovedApart();
  Evaluation ev = evaluate(lib(), d, {}, &skinStage);
  REQUIRE(ev.state);
  for (Slot s : allSlots())
    if (const PartState* p = ev.state->part(s)) CHECK(finite(*p));
  for (const ConnectionStats& st : ev.state->connections) {
    INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
    REQUIRE(st.skin.ran);
    for (const std::string& pr : st.skin.problems) UNSCOPED_INFO(pr);
    CHECK(st.skin.problems.empty());
    CHECK(st.made.seamPairs.size() == size_t(borderVertexCount(*borderKind(st.connection.out, st.connection.in))));
  }
  // Every seam pair is coincident at the end (later connections never move earlier seams).
  for (const ConnectionStats& st : ev.state->connections) {
    const PartState& out = *ev.state->part(st.connection.out);
    const PartState& in = *ev.state->part(st.connection.in);
    for (const auto& p : st.made.seamPairs) CHECK(glm::length(out.skin.positions[p[0]] - in.skin.positions[p[1]]) < 1e-5f);
  }
}

TEST_CASE("the merged skin of a whole creature is a closed 2-manifold of quads", "[skin][animals][merge]") {
  for (const char* id : {"dog", "horse", "eagle"}) {
    if (!lib().find(id)) continue;
    INFO(id);
    Document d;
    for (Slot s : allSlots())
      if (lib().part(id, s)) d.parts.push_back({s, id});
    for (Slot s : {Slot::Neck, Slot::Abdomen, Slot::Tail, Slot::LtUpperArm, Slot::RtUpperArm, Slot::LtForearm,
                   Slot::RtForearm, Slot::LtManus, Slot::RtManus, Slot::LtThigh, Slot::RtThigh, Slot::LtLowerLeg,
                   Slot::RtLowerLeg, Slot::LtPes, Slot::RtPes})
      d.connections.push_back({s, *proximalSlot(s)});
    d.connections.push_back({Slot::Neck, Slot::Head});
    d.find(Slot::Head)->translate = {0, 0.05f, 0.08f};
    Evaluation ev = evaluate(lib(), d, {}, &skinStage);
    REQUIRE(ev.state);
    MergedSurface m = mergeCreature(*ev.state);
    REQUIRE(m.ok());
    CHECK(m.droppedQuads == 0);
    QuadTopologyReport topo = checkQuadTopology(m.mesh);
    INFO(topo.firstProblem);
    CHECK(topo.ok());
    CHECK(boundaryLoops(m.mesh).empty());
    // Every part's bones stay inside the merged skin.
    TriMesh closed = triangulate(m.mesh);
    int outside = 0, total = 0;
    for (Slot s : allSlots())
      if (const PartState* p = ev.state->part(s))
        for (const BoneState& b : p->bones) {
          total += int(b.mesh.positions.size());
          outside += int(pointsOutside(closed, b.mesh.positions).size());
        }
    INFO(outside << " of " << total << " bone vertices outside");
    CHECK(outside < total / 50);  // under 2 %
  }
}

TEST_CASE("every example creature assembles closed, with coincident seams, every joint holding and the bones under the skin",
          "[skin][examples]") {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(BM_ASSETS_DIR) + "/../examples"))
    if (e.path().string().size() > 11 && e.path().string().rfind(".beast.json") == e.path().string().size() - 11)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 4);
  for (const std::filesystem::path& file : files) {
    INFO(file.filename().string());
    io::LoadedDocument ld = io::loadDocument(file);
    REQUIRE(ld.problems.empty());
    Evaluation ev = evaluate(lib(), ld.document, {}, &skinStage);
    REQUIRE(ev.state);
    for (const JointCheck& j : ev.joints) {
      INFO(j.name);
      CHECK(j.holds);
    }
    int boneVertices = 0, outside = 0;
    for (const ConnectionStats& st : ev.state->connections) {
      INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
      CHECK(st.skin.problems.empty());
      outside += st.skin.boneVerticesOutside;
      // Smoothing keeps the volume of the two parts it blends (within 10 %; most lose under 3 %).
      REQUIRE(st.skin.volumeMeasured);
      CHECK(std::fabs(st.skin.volumeAfter - st.skin.volumeBefore) < 0.1 * st.skin.volumeBefore);
      for (const auto& pr : st.made.seamPairs)
        CHECK(glm::length(ev.state->part(st.connection.out)->skin.positions[pr[0]] -
                          ev.state->part(st.connection.in)->skin.positions[pr[1]]) < 1e-5f);
    }
    for (Slot s : allSlots())
      if (const PartState* p = ev.state->part(s)) {
        CHECK(finite(*p));
        for (const BoneState& b : p->bones) boneVertices += int(b.mesh.positions.size());
      }
    MergedSurface m = mergeCreature(*ev.state);
    REQUIRE(m.ok());
    CHECK(checkQuadTopology(m.mesh).ok());
    CHECK(boundaryLoops(m.mesh).empty());
    // The skin stage pushes the skin back out where smoothing let a bone through: none is left,
    // when each connection ran, in the final state (a later connection reshaping a skin over a
    // neighbour's bone), and counted independently by ray winding on the welded skin (where
    // parts overlap by design, parity would call the overlap outside).
    INFO(outside << " of " << boneVertices << " bone vertices outside when their connections ran");
    CHECK(outside == 0);
    std::vector<glm::vec3> bones;
    for (const auto& [slot, count] : boneVerticesOutsideEachPart(*ev.state)) {
      INFO(slotName(slot) << " in the final state");
      CHECK(count == 0);
      for (const BoneState& b : ev.state->part(slot)->bones)
        bones.insert(bones.end(), b.mesh.positions.begin(), b.mesh.positions.end());
    }
    CHECK(parity::outsideByWinding(m.mesh, bones) == 0);
  }
}

TEST_CASE("every connection kind survives random placements: tiny and huge scales, far apart, overlapping, flipped",
          "[rules][animals][robust]") {
  const std::vector<std::string> ids = lib().animalsWith(Slot::Chest);
  REQUIRE_FALSE(ids.empty());
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> pos(-2, 2), ang(-180, 180), lg(-2, 2);
  std::uniform_int_distribution<size_t> pick(0, ids.size() - 1);
  int runs = 0;
  for (Slot out : allSlots()) {
    for (Slot in : neighbours(out)) {
      for (int k = 0; k < 3; ++k) {
        const std::string a = ids[pick(rng)], b = ids[pick(rng)];
        if (!lib().part(a, out) || !lib().part(b, in)) continue;
        Document d;
        d.parts = {{in, b}, {out, a}};
        PartPlacement& p = d.parts[1];
        switch (k) {
          case 0: p.translate = {pos(rng), pos(rng), pos(rng)}; p.rotateDegrees = {0, 40, 0}; break;
          case 1: p.scale = std::pow(10.0f, lg(rng)); p.rotateDegrees = {0, 40, 0}; break;
          default: p.snap = true; p.scale = k % 2 ? 0.01f : 1.0f; break;  // overlapping, at the socket
        }
        d.connections = {{out, in}};
        INFO(a << " " << slotName(out) << " -> " << b << " " << slotName(in) << " case " << k);
        Evaluation ev = evaluate(lib(), d, {}, &skinStage);
        REQUIRE(ev.state);
        CHECK(finite(*ev.state->part(out)));
        CHECK(finite(*ev.state->part(in)));
        ++runs;
      }
    }
  }
  CHECK(runs > 60);
}

TEST_CASE("connecting an animal's own spine where it sits keeps its vertebra count", "[rules][animals][typeB]") {
  for (const char* id : {"dog", "cat", "horse", "bear", "eagle", "crocodile", "giraffe", "human", "trex", "lion", "bull", "bat"}) {
    if (!lib().find(id)) continue;
    INFO(id);
    Document d;
    for (Slot s : allSlots())
      if (lib().part(id, s)) d.parts.push_back({s, id});
    d.connections = {{Slot::Neck, Slot::Chest}, {Slot::Abdomen, Slot::Chest}, {Slot::Neck, Slot::Head}};
    if (lib().part(id, Slot::Tail)) d.connections.push_back({Slot::Tail, Slot::Abdomen});
    Evaluation ev = evaluate(lib(), d);
    REQUIRE(ev.state);
    for (const ConnectionStats& st : ev.state->connections) {
      INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
      CHECK(st.made.vertebraeAdded == 0);
      CHECK(st.made.vertebraeRemoved == 0);
      // Nor are the vertebrae spread apart or pushed together.
      for (const auto& b : st.bones)
        if (b.rule == "B (vertebra curve)") CHECK(b.lengthRatio == Approx(1.0f).margin(0.05f));
    }
  }
}

TEST_CASE("snapping parts land on the trunk whatever order their connections come in", "[placement][animals]") {
  // An eagle's head and neck on a dog, the head's connection listed first: the neck snaps onto
  // the chest (its proximal neighbour), the head onto the snapped neck. (They used to snap onto
  // each other where the eagle has them, and connecting then grew the neck by 117 vertebrae.)
  Document d;
  d.parts = {{Slot::Chest, "dog"}, {Slot::Head, "eagle"}, {Slot::Neck, "eagle"}};
  d.find(Slot::Head)->snap = true;
  d.find(Slot::Neck)->snap = true;
  d.connections = {{Slot::Head, Slot::Neck}, {Slot::Neck, Slot::Chest}};
  CreatureState st;
  placeParts(lib(), d, st);
  auto centreOf = [&](Slot part, Slot towards) {
    const PartState* p = st.part(part);
    REQUIRE(p);
    const Border* b = p->findBorder(towards);
    REQUIRE(b);
    return borderFrame(p->skin, b->loop).centre;
  };
  CHECK(glm::length(centreOf(Slot::Neck, Slot::Chest) - centreOf(Slot::Chest, Slot::Neck)) < 1e-3f);
  CHECK(glm::length(centreOf(Slot::Head, Slot::Neck) - centreOf(Slot::Neck, Slot::Head)) < 1e-3f);
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  for (const ConnectionStats& c : ev.state->connections) CHECK(c.made.vertebraeAdded == 0);
}

namespace {
// The largest displacement of any bone vertex of `part` between two states, relative to that
// bone's size (its rest bounding-box diagonal), with the bone it happened in. Bones are matched
// by id; a bone added or removed counts as infinitely moved.
struct Displacement {
  float relative = 0, metres = 0;
  std::string bone;
};
Displacement largestBoneDisplacement(const PartState& now, const PartState& rest) {
  Displacement d;
  for (const BoneState& r : rest.bones) {
    const BoneState* b = nullptr;
    for (const BoneState& x : now.bones)
      if (x.id == r.id) b = &x;
    if (!b || b->mesh.positions.size() != r.mesh.positions.size()) return {1e30f, 1e30f, r.name + " (gone)"};
    const float size = std::max(1e-9f, glm::length(bounds(r.mesh.positions).size()));
    for (size_t i = 0; i < r.mesh.positions.size(); ++i) {
      const float m = glm::length(b->mesh.positions[i] - r.mesh.positions[i]);
      if (m / size > d.relative) d = {m / size, m, r.name};
    }
  }
  if (now.bones.size() != rest.bones.size()) d = {1e30f, 1e30f, "(bones added)"};
  return d;
}
}  // namespace

TEST_CASE("every built-in animal's limb, girdle and spine parts connected where they sit change no bone",
          "[rules][animals][rest]") {
  // Each limb part to its proximal neighbour (types 1, and the manus / pes special case), and the
  // girdles to the limbs (type 2 chest -> upper arm, type 8 abdomen -> thigh), one at a time.
  std::vector<PartConnection> connections;
  for (Slot s : allSlots()) {
    const Region r = slotRegion(s);
    if (r == Region::Head || r == Region::Neck || r == Region::Chest || r == Region::Abdomen || r == Region::Tail)
      continue;
    connections.push_back({s, *proximalSlot(s)});
    if (r == Region::UpperArm || r == Region::Thigh) connections.push_back({*proximalSlot(s), s});
  }
  // The spine both ways (type B, and type 4 head -> neck): each chain keeps its own rest junction.
  const Slot spine[] = {Slot::Head, Slot::Neck, Slot::Chest, Slot::Abdomen, Slot::Tail};
  for (Slot a : spine)
    for (Slot b : spine)
      if (connectionAllowed(a, b)) connections.push_back({a, b});
  // 1e-4 of the bone's size: float noise of a no-op, far below any visible change.
  constexpr float kTolerance = 1e-4f;
  int runs = 0;
  for (const Animal& animal : lib().animals) {
    const std::string& id = animal.info.id;
    for (const PartConnection& c : connections) {
      if (!lib().part(id, c.out) || !lib().part(id, c.in)) continue;
      Document d;
      d.parts = {{c.in, id}, {c.out, id}};
      Document placed = d;
      d.connections = {c};
      Evaluation ev = evaluate(lib(), d), ev0 = evaluate(lib(), placed);
      REQUIRE(ev.state);
      REQUIRE(ev0.state);
      for (Slot s : {c.out, c.in}) {
        const Displacement m = largestBoneDisplacement(*ev.state->part(s), *ev0.state->part(s));
        INFO(id << " " << slotName(c.out) << " -> " << slotName(c.in) << ": " << slotName(s) << " " << m.bone
                << " moved " << m.metres << " m, " << m.relative << " of its size");
        CHECK(m.relative < kTolerance);
      }
      ++runs;
    }
  }
  CHECK(runs >= 9 * 18);
}

TEST_CASE("chest -> a turned neck: each rib turns and moves with its vertebra as one rigid piece",
          "[rules][animals][typeB][ribs]") {
  // The dog's neck turned 40 degrees sideways about its pivot: the chest's front thoracics bend
  // along the spine curve towards it, and their ribs must turn with them (thesis type 5).
  Document d;
  d.parts = {{Slot::Chest, "dog"}, {Slot::Neck, "dog"}};
  d.find(Slot::Neck)->rotateDegrees = {0, 40, 0};
  d.connections = {{Slot::Chest, Slot::Neck}};
  Document placed = d;
  placed.connections.clear();
  Evaluation ev = evaluate(lib(), d), ev0 = evaluate(lib(), placed);
  REQUIRE(ev.state);
  const PartState& chest = *ev.state->part(Slot::Chest);
  const PartState& rest = *ev0.state->part(Slot::Chest);
  float largestTurn = 0;
  int ribs = 0;
  for (const BoneState& rib : chest.bones) {
    auto n = parseBoneName(rib.name);
    if (!n || n->base != BoneBase::Rib) continue;
    const std::string vertebra = formatBoneName({Side::Center, BoneBase::Thoracic, n->index, -1});
    const BoneState* v = chest.findBone(vertebra);
    const BoneState* v0 = rest.findBone(vertebra);
    const BoneState* rib0 = rest.findBone(rib.name);
    REQUIRE(v);
    REQUIRE(v0);
    REQUIRE(rib0);
    // The vertebra's turn, from its front-back axis (type B turns it by the smallest rotation).
    const glm::vec3 a0 = glm::normalize(v0->joint("front") - v0->joint("back"));
    const glm::vec3 a1 = glm::normalize(v->joint("front") - v->joint("back"));
    largestTurn = std::max(largestTurn, std::acos(std::clamp(glm::dot(a0, a1), -1.0f, 1.0f)));
    const glm::quat q = rotationBetween(a0, a1);
    INFO(rib.name);
    for (const char* j : {"head", "mid", "tip"}) {
      const glm::vec3 expected = v->joint("mid") + q * (rib0->joint(j) - v0->joint("mid"));
      CHECK(glm::length(rib.joint(j) - expected) < 1e-4f);
    }
    ++ribs;
  }
  CHECK(ribs >= 20);
  CHECK(largestTurn > 0.1f);  // radians: the test would not see a translation-only follow otherwise
}

TEST_CASE("chest -> a neck moved away: each inserted thoracic carries copies of its template's ribs, named with it",
          "[rules][animals][typeB][ribs]") {
  Document d;
  d.parts = {{Slot::Chest, "dog"}, {Slot::Neck, "dog"}};
  d.find(Slot::Neck)->translate = {0, 0.02f, 0.12f};
  d.connections = {{Slot::Chest, Slot::Neck}};
  Evaluation ev = evaluate(lib(), d);
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  REQUIRE(st.made.vertebraeAdded >= 2);
  const PartState& chest = *ev.state->part(Slot::Chest);
  const PartAsset& rest = *lib().part("dog", Slot::Chest);
  const std::vector<std::string> names = chest.boneNames();
  const std::vector<std::string> thoracics = expandSeries("Thoracic", names);
  CHECK(thoracics.size() == 13u + size_t(st.made.vertebraeAdded));
  // Every thoracic has its pair of ribs, under its own index, and every name is used once.
  for (const std::string& n : names) CHECK(std::count(names.begin(), names.end(), n) == 1);
  CHECK(expandSeries("LtRib", names).size() == thoracics.size());
  CHECK(expandSeries("RtRib", names).size() == thoracics.size());
  // An inserted thoracic's ribs sit on it as the template's (Thoracic01's) sit on it at rest.
  const Bone& t0 = *rest.findBone("Thoracic01");
  int inserted = 0;
  for (const BoneState& v : chest.bones) {
    if (!v.inserted || parseBoneName(v.name)->base != BoneBase::Thoracic) continue;
    ++inserted;
    const int index = parseBoneName(v.name)->index;
    INFO(v.name);
    const glm::vec3 a0 = glm::normalize(t0.jointPosition(*t0.findJoint("front")) - t0.jointPosition(*t0.findJoint("back")));
    const glm::vec3 a1 = glm::normalize(v.joint("front") - v.joint("back"));
    const glm::quat q = rotationBetween(a0, a1);
    for (Side side : {Side::Left, Side::Right}) {
      const BoneState* rib = chest.findBone(formatBoneName({side, BoneBase::Rib, index, -1}));
      REQUIRE(rib);
      CHECK(rib->inserted);
      const Bone& rib0 = *rest.findBone(formatBoneName({side, BoneBase::Rib, 1, -1}));
      for (const char* j : {"head", "tip"}) {
        const glm::vec3 expected =
            v.joint("mid") + q * (rib0.jointPosition(*rib0.findJoint(j)) - t0.jointPosition(*t0.findJoint("mid")));
        CHECK(glm::length(rib->joint(j) - expected) < 1e-4f);
      }
    }
  }
  CHECK(inserted == st.made.vertebraeAdded);
  // The original ribs were renumbered with their vertebrae: each rib's head still sits by the
  // thoracic with its index.
  for (const BoneState& rib : chest.bones) {
    auto n = parseBoneName(rib.name);
    if (n->base != BoneBase::Rib) continue;
    const BoneState* v = chest.findBone(formatBoneName({Side::Center, BoneBase::Thoracic, n->index, -1}));
    REQUIRE(v);
    INFO(rib.name);
    CHECK(glm::length(rib.joint("head") - v->joint("mid")) < 0.05f);
  }
}

TEST_CASE("every built-in animal connected whole where it sits changes no bone, spine and digits included",
          "[rules][animals][rest]") {
  // The editor's "From a whole animal": every part connected to its proximal neighbour (the neck
  // to the head), all at once, with the full skin stage; no bone may move (issue 10).
  constexpr float kTolerance = 1e-4f;  // of the bone's size, as above
  for (const Animal& animal : lib().animals) {
    const std::string& id = animal.info.id;
    Document placed;
    for (Slot s : allSlots())
      if (lib().part(id, s)) placed.parts.push_back({s, id});
    Document d = placed;
    for (Slot s : allSlots()) {
      if (!lib().part(id, s) || !proximalSlot(s) || !lib().part(id, *proximalSlot(s))) continue;
      d.connections.push_back(s == Slot::Head ? PartConnection{Slot::Neck, Slot::Head} : PartConnection{s, *proximalSlot(s)});
    }
    Evaluation ev = evaluate(lib(), d, {}, &skinStage), ev0 = evaluate(lib(), placed);
    REQUIRE(ev.state);
    for (Slot s : allSlots()) {
      const PartState* p = ev.state->part(s);
      if (!p) continue;
      const Displacement m = largestBoneDisplacement(*p, *ev0.state->part(s));
      INFO(id << " " << slotName(s) << " " << m.bone << " moved " << m.metres << " m, " << m.relative << " of its size");
      CHECK(m.relative < kTolerance);
    }
  }
}

