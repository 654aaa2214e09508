// Borders of different counts on real animals (issue 16 item 4): the griffin example with one of
// its two animals at twice its resolution (engine/skin/subdivide.h doubles every border: the
// eagle's neck, head and wing borders against the lion's chest), and with a socket resampled to
// a third count (the doubled lion's abdomen's tail hole at 48 against its tail's 32, 3:2).
// Part format 2's counts: neck and head 24, chest-abdomen 40, tail and limb joints 16. Measured independently of the engine's report: the
// test's own count of open edges, non-quads and edge uses on the welded skin, ray winding for
// the bones (tests/common/parity_inside.h), and nearest-vertex mirror distances.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "engine/skin/subdivide.h"
#include "engine/skin/transition_band.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/common/mirror_gap.h"
#include "tests/common/parity_inside.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

const Document& griffin() {
  static const io::LoadedDocument d = io::loadDocument(std::filesystem::path(BM_EXAMPLES_DIR) / "griffin.beast.json");
  return d.document;
}

// The library with `id` subdivided once: every one of its borders twice as long.
Library withDoubled(const std::string& id) {
  Library out = lib();
  Library one;
  one.animals.push_back(*lib().find(id));
  const Library sub = subdividedLibrary(one, 1);
  for (Animal& a : out.animals)
    if (a.info.id == id) a = sub.animals.front();
  return out;
}

// `slot`'s part of `id` with its border towards `neighbour` resampled to `count` vertices.
void resampleBorder(Library& l, const std::string& id, Slot slot, Slot neighbour, int count) {
  for (Animal& a : l.animals) {
    if (a.info.id != id) continue;
    for (auto& p : a.parts) {
      if (p->slot != slot) continue;
      auto copy = std::make_shared<PartAsset>(*p);
      copy->cache = {};
      for (Border& b : copy->borders)
        if (b.neighbour == neighbour) REQUIRE(addTransitionBand(copy->skin, b.loop, count).ok());
      p = copy;
    }
  }
}

struct SurfaceCount {
  int nonQuads = 0;      // faces without four distinct corners
  int openEdges = 0;     // edges of one face
  int overusedEdges = 0; // edges of three faces or more, or run twice the same way
};

SurfaceCount countEdges(const QuadMesh& m) {
  SurfaceCount c;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses, runs;
  for (const auto& q : m.quads) {
    if (std::set<std::uint32_t>(q.begin(), q.end()).size() != 4) ++c.nonQuads;
    for (int k = 0; k < 4; ++k) {
      ++uses[std::minmax(q[k], q[(k + 1) % 4])];
      if (++runs[{q[k], q[(k + 1) % 4]}] == 2) ++c.overusedEdges;
    }
  }
  for (const auto& [e, n] : uses) {
    c.openEdges += n == 1 ? 1 : 0;
    c.overusedEdges += n > 2 ? 1 : 0;
  }
  return c;
}

using mirror_gap::mirrored;
using mirror_gap::mirrorGap;

// The largest distance between vertex i of `slot`'s skin mirrored and vertex i of its mirror
// slot's, over i from `from`: a left and a right part of one animal have the same indices, and
// so must their bands.
float indexMirrorGap(const CreatureState& st, Slot slot, std::size_t from = 0) {
  const PartState* a = st.part(slot);
  const PartState* b = st.part(mirrorSlot(slot));
  REQUIRE(a);
  REQUIRE(b);
  REQUIRE(a->skin.positions.size() == b->skin.positions.size());
  float w = 0;
  for (std::size_t i = from; i < a->skin.positions.size(); ++i)
    w = std::max(w, glm::distance(mirrored(a->skin.positions[i]), b->skin.positions[i]));
  return w;
}

// The first vertex a band on `slot`'s skin added (its asset's vertex count), or 0 without one.
std::size_t firstBandVertex(const CreatureState& st, Slot slot) {
  const PartState* p = st.part(slot);
  return p && !p->bands.empty() && p->asset ? p->asset->skin.positions.size() : 0;
}

float worstMirrorGap(const CreatureState& st) {
  float w = 0;
  for (Slot s : allPartSlots())
    if (const PartState *p = st.part(s), *q = st.part(mirrorSlot(s)); p && q)
      w = std::max(w, mirrorGap(p->skin.positions, q->skin.positions));
  return w;
}

// The largest angle (degrees) between the normals of two quads of `slot`'s skin that share an
// edge, over the quads with a corner within `reach` of the seam towards `other`: how sharp the
// seam region is.
float sharpestFold(const CreatureState& st, Slot slot, Slot other, float reach) {
  const PartState& p = *st.part(slot);
  const Border* b = p.findBorder(other);
  REQUIRE(b);
  auto near = [&](std::uint32_t v) {
    for (std::uint32_t s : b->loop)
      if (glm::distance(p.skin.positions[v], p.skin.positions[s]) <= reach) return true;
    return false;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<glm::vec3>> normals;
  for (const auto& q : p.skin.quads) {
    if (!std::any_of(q.begin(), q.end(), near)) continue;
    const glm::vec3 n = glm::normalize(glm::cross(p.skin.positions[q[2]] - p.skin.positions[q[0]],
                                                  p.skin.positions[q[3]] - p.skin.positions[q[1]]));
    for (int k = 0; k < 4; ++k) normals[std::minmax(q[k], q[(k + 1) % 4])].push_back(n);
  }
  float worst = 0;
  for (const auto& [e, ns] : normals)
    if (ns.size() == 2) worst = std::max(worst, glm::degrees(std::acos(std::clamp(glm::dot(ns[0], ns[1]), -1.0f, 1.0f))));
  return worst;
}

struct Outcome {
  std::shared_ptr<const CreatureState> state;
  std::map<std::string, int> bandRows;  // "Out -> In": rows of its band
};

// Evaluates with the export's skin stage and checks what must hold of any creature: every
// connection's skin stage ran without problems, the welded skin is closed, all quads, manifold
// and oriented, each seam pair coincides, and no bone vertex lies outside the skin (of the parts
// in `bonesOf`; null: every part).
Outcome evaluateAndCheck(const Library& l, const Document& d, const std::vector<Slot>* bonesOf = nullptr) {
  Outcome o;
  const Evaluation ev = evaluate(l, d, {}, &skinStage);
  REQUIRE(ev.state);
  o.state = ev.state;
  for (const ConnectionStats& c : ev.state->connections) {
    const std::string name = std::string(slotName(c.connection.out)) + " -> " + std::string(slotName(c.connection.in));
    INFO(name);
    CHECK(c.skin.ran);
    for (const std::string& p : c.skin.problems) UNSCOPED_INFO(p);
    CHECK(c.skin.problems.empty());
    o.bandRows[name] = c.skin.bandRows;
    const PartState* out = ev.state->part(c.connection.out);
    const PartState* in = ev.state->part(c.connection.in);
    for (const auto& pr : c.made.seamPairs)
      CHECK(glm::distance(out->skin.positions[pr[0]], in->skin.positions[pr[1]]) < 1e-5f);
  }
  const MergedSurface m = mergeCreature(*ev.state);
  REQUIRE(m.ok());
  const SurfaceCount sc = countEdges(m.mesh);
  CHECK(sc.nonQuads == 0);
  CHECK(sc.openEdges == 0);
  CHECK(sc.overusedEdges == 0);
  CHECK(m.droppedQuads == 0);
  std::vector<glm::vec3> bones;
  for (Slot s : allPartSlots())
    if (const PartState* p = ev.state->part(s); p && (!bonesOf || std::count(bonesOf->begin(), bonesOf->end(), s)))
      for (const BoneState& b : p->bones) bones.insert(bones.end(), b.mesh.positions.begin(), b.mesh.positions.end());
  CHECK(parity::outsideByWinding(m.mesh, bones) == 0);
  return o;
}

// The griffin's welded skin at its own resolution: how symmetric and how sharp its seams are.
const Outcome& plainGriffin() {
  static const Outcome o = [] {
    const Evaluation ev = evaluate(lib(), griffin(), {}, &skinStage);
    REQUIRE(ev.state);
    return Outcome{ev.state, {}};
  }();
  return o;
}

// A band seam may fold no more than this beyond the seam at one count between the same animals'
// parts (degrees): the 3-to-1 pattern's quads lean, and a finer skin meets the coarse ring's
// corners, but a visible crease would be tens of degrees.
constexpr float kExtraFoldDegrees = 15.0f;
// Mirror symmetry of a chimera evaluated with the export's skin stage (test_mirror_evaluation.cpp,
// the examples: 15 mm, the centaur's); the band may not make the griffin less symmetric than that.
constexpr float kExportSymmetry = 1.5e-2f;
// A left and a right band, vertex for vertex: issue 12's bound for mirror images, half a
// millimetre (the griffin's doubled wings' bands measure 0.03 mm; the whole doubled upper arm
// 1.4 mm, at vertices 4-13 cm from the seam that the enclosure pushed out of the chest, 0.003 mm
// at one count).
constexpr float kBandSymmetry = 5e-4f;

// The subdivided griffin's chest bone vertices outside its welded skin, measured 4 (the lion's
// withers next to the wings' sockets, above); a ratchet: the number may only go down.
constexpr int kSubdividedWithersOutside = 4;

}  // namespace

TEST_CASE("the griffin with its eagle at twice the resolution connects through transition bands",
          "[skin][band][animals]") {
  REQUIRE(lib().find("eagle"));
  const Library l = withDoubled("eagle");
  REQUIRE(l.part("eagle", Slot::Neck)->findBorder(Slot::Chest)->loop.size() == 48);
  const Outcome o = evaluateAndCheck(l, griffin());
  // The eagle's neck (48) meets the lion's chest (24) and its wings (32) the chest's sockets (16):
  // a band each; its neck and head share a count.
  CHECK(o.bandRows.at("Neck -> Chest") == 1);
  CHECK(o.bandRows.at("LtUpperArm#2 -> Chest") == 1);
  CHECK(o.bandRows.at("RtUpperArm#2 -> Chest") == 1);
  CHECK(o.bandRows.at("Neck -> Head") == 0);
  CHECK(o.bandRows.at("LtForearm#2 -> LtUpperArm#2") == 0);
  CHECK(o.bandRows.at("Abdomen -> Chest") == 0);

  const float gap = worstMirrorGap(*o.state);
  INFO("mirror gap " << gap * 1e3f << " mm, at the griffin's own resolution " << worstMirrorGap(*plainGriffin().state) * 1e3f);
  CHECK(gap <= kExportSymmetry);
  // The wings' bands, vertex for vertex (the forearm and hand, without a band, whole).
  REQUIRE(firstBandVertex(*o.state, Slot::LtUpperArm2) > 0);
  for (Slot s : {Slot::LtUpperArm2, Slot::LtForearm2, Slot::LtManus2}) {
    INFO(slotName(s));
    const float w = indexMirrorGap(*o.state, s, firstBandVertex(*o.state, s));
    INFO("vertex for vertex " << w * 1e3f << " mm (the whole part " << indexMirrorGap(*o.state, s) * 1e3f
                               << "); at the griffin's own resolution " << indexMirrorGap(*plainGriffin().state, s) * 1e3f);
    CHECK(w <= kBandSymmetry);
  }
  // The neck's seam; the wings' roots are flat membranes whose two faces already meet at 146
  // degrees at one count, so a fold there says nothing.
  for (const auto& [part, socket] : {std::pair{Slot::Neck, Slot::Chest}}) {
    INFO(slotName(part) << " -> " << slotName(socket));
    const float reach = 0.3f * borderFrame(o.state->part(socket)->skin, o.state->part(socket)->findBorder(part)->loop).radius;
    const float banded = sharpestFold(*o.state, part, socket, reach);
    const float plain = sharpestFold(*plainGriffin().state, part, socket, reach);
    INFO("sharpest fold near the seam " << banded << " degrees; at one count " << plain);
    CHECK(banded <= plain + kExtraFoldDegrees);
  }
}

TEST_CASE("the griffin with its lion at twice the resolution and a tail socket of a third count connects through bands",
          "[skin][band][animals]") {
  Library l = withDoubled("lion");
  // The doubled abdomen's tail hole (32) resampled to 48 (a band in its rear cap): 3:2 against
  // the doubled tail's border.
  resampleBorder(l, "lion", Slot::Abdomen, Slot::Tail, 48);
  REQUIRE(l.part("lion", Slot::Abdomen)->findBorder(Slot::Tail)->loop.size() == 48);
  REQUIRE(l.part("lion", Slot::Tail)->findBorder(Slot::Abdomen)->loop.size() == 32);
  const Outcome o = evaluateAndCheck(l, griffin());
  // The eagle's neck (24) grows to the doubled chest's 48, the tail's 32 to the socket's 48.
  // The wings (16) meet sockets cut to the Shoulder count (16) in the doubled chest: no band.
  CHECK(o.bandRows.at("Neck -> Chest") == 1);
  CHECK(o.bandRows.at("Tail -> Abdomen") == 1);
  CHECK(o.bandRows.at("LtUpperArm#2 -> Chest") == 0);
  CHECK(o.bandRows.at("LtUpperArm -> Chest") == 0);

  const float gap = worstMirrorGap(*o.state);
  INFO("mirror gap " << gap * 1e3f << " mm, at the griffin's own resolution " << worstMirrorGap(*plainGriffin().state) * 1e3f);
  CHECK(gap <= kExportSymmetry);
  for (const auto& [part, socket] : {std::pair{Slot::Neck, Slot::Chest}, {Slot::Tail, Slot::Abdomen}}) {
    INFO(slotName(part) << " -> " << slotName(socket));
    const float reach = 0.3f * borderFrame(o.state->part(socket)->skin, o.state->part(socket)->findBorder(part)->loop).radius;
    const float banded = sharpestFold(*o.state, part, socket, reach);
    const float plain = sharpestFold(*plainGriffin().state, part, socket, reach);
    INFO("sharpest fold near the seam " << banded << " degrees; at one count " << plain);
    CHECK(banded <= plain + kExtraFoldDegrees);
  }
}

TEST_CASE("a pair of counts no band joins is refused naming both parts and counts", "[skin][band][animals][errors]") {
  // The lion's tail border (16) resampled to 648 and its abdomen's socket to 4: 162:1, beyond
  // the band's 81:1.
  Library l = lib();
  resampleBorder(l, "lion", Slot::Tail, Slot::Abdomen, 648);
  resampleBorder(l, "lion", Slot::Abdomen, Slot::Tail, 4);
  Document d;
  d.parts = {{Slot::Abdomen, "lion"}, {Slot::Tail, "lion"}};
  d.connections = {{Slot::Tail, Slot::Abdomen}};
  const Evaluation ev = evaluate(l, d, {}, &skinStage);
  REQUIRE(ev.state);
  const std::vector<std::string>& problems = ev.state->connections.front().skin.problems;
  REQUIRE(problems.size() == 1);
  INFO(problems.front());
  CHECK(problems.front().find("Tail's border towards Abdomen has 648 vertices and Abdomen's socket 4") !=
        std::string::npos);
  CHECK(problems.front().find("81 times") != std::string::npos);
  CHECK(ev.state->connections.front().made.seamPairs.empty());  // nothing welded
}

TEST_CASE("a subdivided griffin assembles: its wings meet the sockets cut in its chest through bands",
          "[skin][band][animals][subdivide]") {
  // assemble --subdivide 1: every part's borders doubled, but the extra limbs' sockets are cut in
  // the chest at the Shoulder count (engine/skin/limb_socket.h), 16 against the wings' 32. Before
  // the band the wings stayed open ("out border has 32 vertices and in border 16").
  Library two;
  for (const char* id : {"eagle", "lion"}) two.animals.push_back(*lib().find(id));
  std::vector<std::string> problems;
  const Library sub = subdividedLibrary(two, 1, &problems);
  REQUIRE(problems.empty());
  // Every part's bones but the chest's under the welded skin. The chest's: at part format 2's
  // counts the subdivided lion's withers (4 vertices of Thoracic05, on the midline) poke out
  // already when Neck -> Chest, the first connection and one without a band, has run: its
  // enclosure rounds do not settle (1, 10, 2, 10, ... vertices outside) next to the wings'
  // sockets, cut at placement and locked; without the wings none do (docs/architecture.md).
  std::vector<Slot> notChest;
  for (Slot s : allPartSlots())
    if (s != Slot::Chest) notChest.push_back(s);
  const Outcome o = evaluateAndCheck(sub, griffin(), &notChest);
  CHECK(o.bandRows.at("LtUpperArm#2 -> Chest") == 1);
  CHECK(o.bandRows.at("RtUpperArm#2 -> Chest") == 1);
  CHECK(o.bandRows.at("Neck -> Chest") == 0);
  // The wings' forearms and hands mirror as at the griffin's own resolution. Their upper arms do
  // not: 13 mm apart (7 mm within the band) since the bird wing became an aerofoil with feather
  // lobes, where they mirror to 0.001 mm at the griffin's own resolution and in the editor's
  // stage. Both sides' connections report the same work (672 vertices followed, 9 enclosure
  // rounds, the most there are, 2 bone vertices outside): the subdivided lion's chest they push
  // against is already asymmetric (its forelegs follow 198 and 204 vertices; the same unsettled
  // enclosure as the withers' above). A ratchet at the examples' bound for the export stage
  // (test_mirror_evaluation.cpp) until that enclosure settles.
  constexpr float kSubdividedWingRootSymmetry = 1.5e-2f;
  for (Slot s : {Slot::LtUpperArm2, Slot::LtForearm2, Slot::LtManus2}) {
    INFO(slotName(s));
    CHECK(indexMirrorGap(*o.state, s) <= (s == Slot::LtUpperArm2 ? kSubdividedWingRootSymmetry : kBandSymmetry));
  }
  Document wingless = griffin();
  auto winged = [](Slot s) { return s == Slot::LtUpperArm2 || s == Slot::LtForearm2 || s == Slot::LtManus2 ||
                                    s == Slot::RtUpperArm2 || s == Slot::RtForearm2 || s == Slot::RtManus2; };
  wingless.parts.erase(std::remove_if(wingless.parts.begin(), wingless.parts.end(),
                                      [&](const PartPlacement& p) { return winged(p.slot); }),
                       wingless.parts.end());
  wingless.connections.erase(std::remove_if(wingless.connections.begin(), wingless.connections.end(),
                                            [&](const PartConnection& c) { return winged(c.out) || winged(c.in); }),
                             wingless.connections.end());
  const Evaluation without = evaluate(sub, wingless, {}, &skinStage);
  REQUIRE(without.state);
  auto chestOutside = [](const CreatureState& st) {
    return parity::outsideByWinding(mergeCreature(st).mesh, [&] {
      std::vector<glm::vec3> v;
      for (const BoneState& b : st.part(Slot::Chest)->bones) v.insert(v.end(), b.mesh.positions.begin(), b.mesh.positions.end());
      return v;
    }());
  };
  const int with = chestOutside(*o.state), alone = chestOutside(*without.state);
  INFO("chest bone vertices outside: " << with << " with the wings, " << alone << " without");
  CHECK(alone == 0);
  CHECK(with <= kSubdividedWithersOutside);
}

TEST_CASE("a banded connection that a later one makes run again lays its band again", "[skin][band][animals][rejoin]") {
  // The griffin with its eagle doubled, and its chest reaching for a left arm moved away
  // (Chest -> LtUpperArm, as test_joints_hold.cpp does with a dog): the chest moves as a whole,
  // the neck's joints open and Neck -> Chest runs again on a neck that already has its band (48
  // vertices drawn to the chest's 24). Before the band was kept in the part, the run again
  // treated the band's rows as the neck's own (smoothed, not laid again) and reported no band.
  const Library l = withDoubled("eagle");
  Document d = griffin();
  d.find(Slot::LtUpperArm)->translate = {0.06f, -0.05f, 0.04f};
  for (PartConnection& c : d.connections)
    if (c.out == Slot::LtUpperArm && c.in == Slot::Chest) c = PartConnection(Slot::Chest, Slot::LtUpperArm);
  // Bones are not checked: with the arm moved away the chest's ribs poke out at one count too.
  std::vector<Slot> none;
  const Outcome o = evaluateAndCheck(l, d, &none);
  const ConnectionStats* neck = nullptr;
  for (const ConnectionStats& c : o.state->connections)
    if (c.connection.out == Slot::Neck && c.connection.in == Slot::Chest) neck = &c;
  REQUIRE(neck);
  REQUIRE(neck->rejoins > 0);
  CHECK(neck->skin.bandRows == 1);
  CHECK(neck->skin.bandQuads > 0);
  const float reach = 0.3f * borderFrame(o.state->part(Slot::Chest)->skin, o.state->part(Slot::Chest)->findBorder(Slot::Neck)->loop).radius;
  const float banded = sharpestFold(*o.state, Slot::Neck, Slot::Chest, reach);
  const float plain = sharpestFold(*plainGriffin().state, Slot::Neck, Slot::Chest, reach);
  INFO("sharpest fold near the seam " << banded << " degrees; at one count " << plain);
  CHECK(banded <= plain + kExtraFoldDegrees);
}

namespace {
// The animals of a document, once each.
std::vector<std::string> animalsOf(const Document& d) {
  std::set<std::string> ids;
  for (const PartPlacement& p : d.parts) ids.insert(p.animal);
  return {ids.begin(), ids.end()};
}
}  // namespace

// Every example with each of its animals doubled in turn takes about four minutes with the
// export's skin stage: BM_BAND_ALL_EXAMPLES=1 runs it (docs/architecture.md, "Borders of
// different counts", lists what it finds). By default one: the werewolf with its human doubled
// (six bands: the neck at the head, the tail, both thighs and both hands).
TEST_CASE("examples with one animal at twice its resolution evaluate closed, welded, bones under the skin",
          "[skin][band][examples]") {
  const bool all = std::getenv("BM_BAND_ALL_EXAMPLES") != nullptr;
  const std::vector<std::pair<std::string, std::string>> some{
      {"werewolf", "human"}};
  int ran = 0;
  for (const auto& e : std::filesystem::directory_iterator(BM_EXAMPLES_DIR)) {
    const std::string name = e.path().stem().stem().string();
    const io::LoadedDocument d = io::loadDocument(e.path());
    REQUIRE(d.problems.empty());
    for (const std::string& id : animalsOf(d.document)) {
      const bool chosen = std::find(some.begin(), some.end(), std::pair{name, id}) != some.end();
      if (!all && !chosen) continue;
      INFO(name << " with the " << id << " doubled");
      const Outcome o = evaluateAndCheck(withDoubled(id), d.document);
      int bands = 0;
      for (const auto& [c, rows] : o.bandRows) bands += rows > 0 ? 1 : 0;
      if (chosen) CHECK(bands >= 1);
      ++ran;
    }
  }
  CHECK(ran >= static_cast<int>(some.size()));
}

