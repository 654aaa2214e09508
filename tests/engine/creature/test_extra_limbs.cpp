// Extra limb pairs on the shipped animals (issue 13 item 4): the chest's socket, wings on a
// quadruped's back, and documents without extras left as they were.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

#include <glm/geometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/creature/extra_limbs.h"
#include "engine/creature/placement.h"
#include "engine/creature/size_match.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/skin_stage.h"
#include "io/library.h"
#include "tests/common/parity_inside.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

const std::vector<std::string>& animals() {
  static const std::vector<std::string> a{"bear", "cat", "crocodile", "dog", "eagle", "giraffe", "horse", "human", "trex"};
  return a;
}

// Every part of `id` where it sits, each connected to the part it hangs from, chest outwards.
Document wholeAnimal(const std::string& id) {
  Document d;
  for (Slot s : allSlots())
    if (lib().part(id, s)) d.parts.push_back({s, id});
  for (int depth = 1; depth <= 4; ++depth)  // a pes hangs four parts from the chest
    for (Slot s : allSlots()) {
      int k = 0;
      for (std::optional<Slot> p = proximalSlot(s); p; p = proximalSlot(*p)) ++k;
      if (k != depth || !lib().part(id, s) || !lib().part(id, *proximalSlot(s))) continue;
      if (s == Slot::Head) d.connections.push_back({Slot::Neck, Slot::Head});
      else d.connections.push_back({s, *proximalSlot(s)});
    }
  return d;
}

// `body` with `wing`'s forelimbs as an extra pair on its back, sized to their sockets and scaled
// by `size`, snapped with `align`, connected chest outwards.
Document withWings(const std::string& body, const std::string& wing, float size = 1.0f,
                   SnapAlign align = SnapAlign::Posture) {
  Document d = wholeAnimal(body);
  for (Side side : {Side::Left, Side::Right})
    for (Region r : {Region::UpperArm, Region::Forearm, Region::Manus}) {
      PartPlacement p;
      p.slot = *instanceSlot(slotOf(r, side), 2);
      p.animal = wing;
      p.snap = true;
      p.align = align;
      if (r == Region::UpperArm) p.attach = LimbAttachment{Slot::Chest, AttachSite::Back};
      d.parts.push_back(p);
      d.connections.push_back({p.slot, *proximalSlot(p.slot)});
    }
  for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2}) {
    const Document before = d;
    matchSizes(lib(), before, d, s);
    for (Slot h : partsHangingFrom(d, s)) d.find(h)->scale *= size;
    d.find(s)->scale *= size;
  }
  return d;
}

// Edges of `m` used by one quad, as sorted pairs.
std::set<std::pair<std::uint32_t, std::uint32_t>> openEdges(const QuadMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i) ++uses[std::minmax(q[i], q[(i + 1) % 4])];
  std::set<std::pair<std::uint32_t, std::uint32_t>> open;
  for (const auto& [e, n] : uses)
    if (n == 1) open.insert(e);
  return open;
}

}  // namespace

TEST_CASE("every chest's socket for an extra limb is a closed loop of the Shoulder's count, all quads, on the back",
          "[extra][socket][animals]") {
  for (const std::string& id : animals()) {
    INFO(id);
    Document d;
    d.parts = {{Slot::Chest, id}};
    for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2}) {
      PartPlacement p{s, "eagle"};
      p.attach = LimbAttachment{};
      d.parts.push_back(p);
    }
    CreatureState st;
    placeParts(lib(), d, st);
    const PartState& chest = *st.part(Slot::Chest);
    const PartAsset& asset = *lib().part(id, Slot::Chest);
    // Two k x k patches gone (k = a quarter of the Shoulder's count): 2k^2 quads and their
    // 2 (k - 1)^2 inner vertices; every vertex still used.
    const std::size_t k = std::size_t(borderVertexCount(BorderKind::Shoulder) / 4);
    CHECK(chest.skin.quads.size() == asset.skin.quads.size() - 2 * k * k);
    CHECK(chest.skin.positions.size() == asset.skin.positions.size() - 2 * (k - 1) * (k - 1));
    std::vector<int> used(chest.skin.positions.size(), 0);
    for (const auto& q : chest.skin.quads) {
      CHECK(std::set<std::uint32_t>(q.begin(), q.end()).size() == 4);
      for (std::uint32_t v : q) ++used.at(v);
    }
    CHECK(std::count(used.begin(), used.end(), 0) == 0);
    // The open edges are exactly the borders' loops, each loop a closed cycle of them.
    std::set<std::pair<std::uint32_t, std::uint32_t>> loops;
    for (const Border& b : chest.borders)
      for (std::size_t i = 0; i < b.loop.size(); ++i) loops.insert(std::minmax(b.loop[i], b.loop[(i + 1) % b.loop.size()]));
    CHECK(openEdges(chest.skin) == loops);
    REQUIRE(chest.borders.size() == asset.borders.size() + 2);
    const Border* lt = chest.findBorder(Slot::LtUpperArm2);
    const Border* rt = chest.findBorder(Slot::RtUpperArm2);
    REQUIRE(lt);
    REQUIRE(rt);
    const int count = borderVertexCount(BorderKind::Shoulder);
    CHECK(int(lt->loop.size()) == count);
    CHECK(int(rt->loop.size()) == count);
    CHECK(std::set<std::uint32_t>(lt->loop.begin(), lt->loop.end()).size() == std::size_t(count));
    // On the back: above the primary shoulder, facing up, on its own side; the two are mirror images.
    const BorderFrame fl = borderFrame(chest.skin, lt->loop), fr = borderFrame(chest.skin, rt->loop);
    const BorderFrame shoulder = borderFrame(chest.skin, chest.findBorder(Slot::LtUpperArm)->loop);
    REQUIRE(fl.valid);
    REQUIRE(fr.valid);
    // Dorsal of the primary shoulder: up for the quadrupeds, towards the back for the human.
    const glm::vec3 dorsal = id == "human" ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    CHECK(glm::dot(fl.centre - shoulder.centre, dorsal) > 0);
    CHECK(glm::dot(fl.normal, dorsal) > 0.3f);
    CHECK(fl.centre.x > 0);
    CHECK(fr.centre.x < 0);
    const float size = glm::length(bounds(chest.skin.positions).size());
    CHECK(glm::length(fl.centre - glm::vec3(-fr.centre.x, fr.centre.y, fr.centre.z)) < 0.01f * size);
  }
}

TEST_CASE("a document without extras places every part as its asset, and its chest has no socket",
          "[extra][animals]") {
  std::mt19937 rng(13);
  for (int i = 0; i < 6; ++i) {
    Document d;
    for (Slot s : allSlots()) {
      std::vector<std::string> with = lib().animalsWith(s);
      d.parts.push_back({s, with[rng() % with.size()]});
    }
    INFO(d.parts[2].animal);
    CreatureState st;
    placeParts(lib(), d, st);
    for (Slot s : allPartSlots()) CHECK((st.part(s) != nullptr) == !isExtraSlot(s));
    for (Slot s : allSlots()) {
      const PartState& p = *st.part(s);
      CHECK(p.skin.positions == p.asset->skin.positions);
      CHECK(p.skin.quads == p.asset->skin.quads);
      REQUIRE(p.borders.size() == p.asset->borders.size());
      for (std::size_t b = 0; b < p.borders.size(); ++b) {
        CHECK(p.borders[b].neighbour == p.asset->borders[b].neighbour);
        CHECK(p.borders[b].loop == p.asset->borders[b].loop);
      }
      CHECK(p.bones.size() == p.asset->bones.size());
    }
  }
}

TEST_CASE("wings on a quadruped's back: closed welded skin, every joint holds, no bone outside",
          "[extra][wings][animals]") {
  // Eagle wings keep their spread (posture); any other animal's arms, which hang down in their own
  // animal, are turned onto the socket (posture would run them down through the body).
  std::mt19937 rng(4);
  std::vector<std::tuple<std::string, std::string, float, SnapAlign>> cases{{"dog", "eagle", 1.0f, SnapAlign::Posture},
                                                                           {"horse", "eagle", 1.0f, SnapAlign::Posture}};
  const std::vector<std::string> bodies{"bear", "cat", "dog", "horse", "giraffe"};
  for (int i = 0; i < 2; ++i) {
    const std::string wing = animals()[rng() % animals().size()];
    cases.emplace_back(bodies[rng() % bodies.size()], wing, std::uniform_real_distribution<float>(0.8f, 1.25f)(rng),
                       wing == "eagle" ? SnapAlign::Posture : SnapAlign::Socket);
  }
  for (const auto& [body, wing, size, align] : cases) {
    INFO(body << " with " << wing << " wings at " << size << (align == SnapAlign::Posture ? ", posture" : ", socket"));
    const Document d = withWings(body, wing, size, align);
    REQUIRE(checkDocument(lib(), d).empty());
    const Evaluation ev = evaluate(lib(), d, {}, &skinStage);
    REQUIRE(ev.state);
    for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2, Slot::LtManus2, Slot::RtManus2}) REQUIRE(ev.state->part(s));
    for (const JointCheck& j : ev.joints) {
      INFO(j.name << " made " << j.made << " now " << j.now);
      CHECK(j.holds);
    }
    // The extra shoulders made their joints: the humerus on its scapula, the scapula on a rib.
    int shoulderJoints = 0;
    for (const ConnectionStats& c : ev.state->connections)
      if (c.connection.out == Slot::LtUpperArm2) shoulderJoints = int(c.made.joints.size());
    CHECK(shoulderJoints == 2);
    const MergedSurface m = mergeCreature(*ev.state);
    REQUIRE(m.ok());
    CHECK(parity::boundaryEdgeCount(m.mesh) == 0);
    std::vector<Slot> all(allPartSlots().begin(), allPartSlots().end());
    CHECK(boneVerticesOutsideSkins(*ev.state, all) == 0);
    std::vector<glm::vec3> bones;
    for (Slot s : allPartSlots())
      if (const PartState* p = ev.state->part(s))
        for (const BoneState& b : p->bones) bones.insert(bones.end(), b.mesh.positions.begin(), b.mesh.positions.end());
    CHECK(parity::outsideByParity(m.mesh, bones) == 0);
  }
}
