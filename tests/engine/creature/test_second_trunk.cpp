// The second trunk on the shipped animals (issue 13 item 4: a centaur): the second chest's
// border where it stands, a human torso on a horse's front (closed welded skin, every joint
// holding, no bone outside, upright), and the rules that run.
#include <catch2/catch.hpp>

#include <map>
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

const Slot kTrunk[] = {Slot::Chest2,      Slot::Neck2,      Slot::Head2,     Slot::LtUpperArm3, Slot::LtForearm3,
                       Slot::LtManus3,    Slot::RtUpperArm3, Slot::RtForearm3, Slot::RtManus3};

// `body` without its neck and head, with `torso`'s chest, neck, head and arms on its chest's front,
// as the editor's Front trunk puts them: posture kept, the arms turned out 12 degrees, sized to
// their sockets, connected chest outwards.
Document centaur(const std::string& body, const std::string& torso) {
  Document d;
  for (Slot s : allSlots())
    if (s != Slot::Neck && s != Slot::Head && lib().part(body, s)) d.parts.push_back({s, body});
  for (Slot s : allSlots()) {
    const std::optional<Slot> p = proximalSlot(s);
    if (p && d.find(s) && d.find(*p)) d.connections.push_back({s, *p});
  }
  std::stable_sort(d.connections.begin(), d.connections.end(), [](const PartConnection& a, const PartConnection& b) {
    auto depth = [](Slot s) {
      int k = 0;
      for (std::optional<Slot> p = proximalSlot(s); p; p = proximalSlot(*p)) ++k;
      return k;
    };
    return depth(a.out) < depth(b.out);
  });
  const Document before = d;
  for (Slot s : kTrunk) {
    PartPlacement p{s, torso};
    p.snap = true;
    p.align = SnapAlign::Posture;
    if (s == Slot::Chest2) p.attach = LimbAttachment{Slot::Chest, AttachSite::Front};
    if (slotRegion(s) == Region::UpperArm) p.rotateDegrees.z = slotSide(s) == Side::Left ? 12.0f : -12.0f;
    d.parts.push_back(p);
    if (s == Slot::Head2) d.connections.push_back({Slot::Neck2, Slot::Head2});
    else d.connections.push_back({s, *proximalSlot(s)});
  }
  matchSizes(lib(), before, d, Slot::Chest2);
  return d;
}

}  // namespace

TEST_CASE("a second chest's abdomen ring is drawn out over its lumbars and closed around a border of the neck's count, all quads",
          "[trunk][socket][animals]") {
  for (const std::string& id : lib().animalsWith(Slot::Chest)) {
    INFO(id);
    const PartAsset& asset = *lib().part(id, Slot::Chest);
    PartState chest = instantiatePart(asset, PartPlacement{Slot::Chest2, id});
    const PartAsset* abdomen = lib().part(id, Slot::Abdomen);
    adoptExtraSlot(chest, Slot::Chest2, nullptr, abdomen);
    // Rings of 40 (as many quads as vertices each), then a 10 x 10 grid without its inner 6 x 6:
    // 64 quads, the band's middle ring of 32 and the hole's 24 vertices.
    const std::size_t added = chest.skin.positions.size() - asset.skin.positions.size();
    CHECK(chest.skin.quads.size() == asset.skin.quads.size() + added + 8);
    CHECK((added - 56) % 40 == 0);
    // The lumbars came along: every one of its own abdomen's, inside the waist drawn out for them.
    int lumbars = 0;
    for (const Bone& b : abdomen->bones) lumbars += b.name.rfind("Lumbar", 0) == 0;
    int brought = 0;
    for (const BoneState& b : chest.bones) brought += b.name.rfind("Lumbar", 0) == 0;
    CHECK(brought == lumbars);
    if (lumbars > 0) CHECK(added > 56);
    CHECK(chest.findBorder(Slot::Abdomen) == nullptr);
    const Border* b = chest.findBorder(Slot::Chest);
    REQUIRE(b);
    CHECK(int(b->loop.size()) == borderVertexCount(BorderKind::NeckChest));
    CHECK(chest.findBorder(Slot::Neck2));
    CHECK(chest.findBorder(Slot::LtUpperArm3));
    std::vector<int> used(chest.skin.positions.size(), 0);
    for (const auto& q : chest.skin.quads) {
      CHECK(std::set<std::uint32_t>(q.begin(), q.end()).size() == 4);
      for (std::uint32_t v : q) ++used.at(v);
    }
    CHECK(std::count(used.begin(), used.end(), 0) == 0);
    // The open edges are exactly the borders' loops; every edge is run once each way (one orientation).
    std::set<std::pair<std::uint32_t, std::uint32_t>> loops;
    for (const Border& x : chest.borders)
      for (std::size_t i = 0; i < x.loop.size(); ++i) loops.insert(std::minmax(x.loop[i], x.loop[(i + 1) % x.loop.size()]));
    CHECK(openEdges(chest.skin) == loops);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& q : chest.skin.quads)
      for (int i = 0; i < 4; ++i) ++directed[{q[i], q[(i + 1) % 4]}];
    for (const auto& [e, n] : directed) CHECK(n == 1);
    // Below the chest: the new border's centre lies below the old ring's, towards the abdomen.
    const BorderFrame ring = borderFrame(asset.skin, asset.findBorder(Slot::Abdomen)->loop);
    const BorderFrame hole = borderFrame(chest.skin, b->loop);
    REQUIRE(hole.valid);
    CHECK(glm::dot(hole.centre - ring.centre, ring.normal) > 0);
    CHECK(hole.radius < ring.radius);
  }
}

TEST_CASE("a centaur: a man's torso on a horse's front, closed welded skin, every joint holds, no bone outside, upright",
          "[trunk][centaur][animals]") {
  const Document d = centaur("horse", "human");
  for (const DocumentProblem& p : checkDocument(lib(), d)) FAIL_CHECK(p.field << ": " << p.message);
  const Evaluation ev = evaluate(lib(), d, {}, &skinStage);
  REQUIRE(ev.state);
  for (Slot s : kTrunk) REQUIRE(ev.state->part(s));
  for (const JointCheck& j : ev.joints) {
    INFO(j.name << " made " << j.made << " now " << j.now);
    CHECK(j.holds);
  }
  // The spine junction: the man's last thoracic meets the horse's first.
  int spineJoints = 0;
  for (const ConnectionStats& c : ev.state->connections)
    if (c.connection.out == Slot::Chest2) {
      spineJoints = int(c.made.joints.size());
      CHECK(c.made.seamPairs.size() == std::size_t(borderVertexCount(BorderKind::NeckChest)));
    }
  CHECK(spineJoints == 1);
  const MergedSurface m = mergeCreature(*ev.state);
  REQUIRE(m.ok());
  CHECK(parity::boundaryEdgeCount(m.mesh) == 0);
  std::vector<Slot> all(allPartSlots().begin(), allPartSlots().end());
  CHECK(boneVerticesOutsideSkins(*ev.state, all) == 0);
  // The independent count by winding on the welded skin, bone by bone so that a failure names
  // the bone (the man's lumbars at the waist lie under a fold of his torso's skin, which covers
  // them twice: parity would call them outside).
  for (Slot s : allPartSlots())
    if (const PartState* p = ev.state->part(s))
      for (const BoneState& b : p->bones) {
        INFO(slotName(s) << " " << b.name);
        CHECK(parity::outsideByWinding(m.mesh, b.mesh.positions) == 0);
      }
  // Upright: the man's head above his chest, his chest above the horse's; the head ahead of the
  // horse's hips, within the horse's length.
  auto centre = [&](Slot s) { return bounds(ev.state->part(s)->skin.positions).centre(); };
  CHECK(centre(Slot::Head2).y > centre(Slot::Chest2).y);
  CHECK(centre(Slot::Chest2).y > centre(Slot::Chest).y);
  const glm::vec3 up = glm::normalize(centre(Slot::Head2) - centre(Slot::Chest2));
  CHECK(up.y > 0.9f);
  // His hands hang at his sides, below his chest, not through the horse's.
  CHECK(centre(Slot::LtManus3).y < centre(Slot::Chest2).y);
  CHECK(centre(Slot::LtManus3).x > 0);
  CHECK(centre(Slot::RtManus3).x < 0);
}

TEST_CASE("a second chest needs its front site and an empty Neck slot; the document check names the field",
          "[trunk][document][animals]") {
  Document d = centaur("horse", "human");
  REQUIRE(checkDocument(lib(), d).empty());
  auto fields = [&](const Document& x) {
    std::vector<std::string> out;
    for (const DocumentProblem& p : checkDocument(lib(), x)) out.push_back(p.field);
    return out;
  };
  const std::size_t chest2 = std::size_t(d.find(Slot::Chest2) - d.parts.data());
  Document back = d;
  back.find(Slot::Chest2)->attach->site = AttachSite::Back;
  CHECK(fields(back) == std::vector<std::string>{"parts[" + std::to_string(chest2) + "].attach.site"});
  Document noAttach = d;
  noAttach.find(Slot::Chest2)->attach.reset();
  CHECK(fields(noAttach) == std::vector<std::string>{"parts[" + std::to_string(chest2) + "].attach"});
  Document neck = d;
  neck.parts.push_back({Slot::Neck, "horse"});
  CHECK(fields(neck) == std::vector<std::string>{"parts[" + std::to_string(chest2) + "].slot"});
}
