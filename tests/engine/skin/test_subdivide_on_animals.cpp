// A subdivided library (engine/skin/subdivide.h) assembles: the built-in dog at --subdivide 1,
// every part connected to its proximal neighbour with the skin stage on.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/mesh_checks.h"
#include "engine/skin/skin_stage.h"
#include "engine/skin/subdivide.h"
#include "io/library.h"

using namespace bm;

namespace {
const Library& lib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}
}  // namespace

TEST_CASE("a subdivided dog assembles with the skin stage: every seam coincides", "[skin][subdivide][animals]") {
  REQUIRE(lib().find("dog"));
  Library one;
  one.animals.push_back(*lib().find("dog"));
  std::vector<std::string> problems;
  const Library sub = subdividedLibrary(one, 1, &problems);
  CHECK(problems.empty());
  for (const std::string& p : problems) UNSCOPED_INFO(p);
  REQUIRE(sub.find("dog"));

  // Every part: four times the quads, borders twice as long, still exactly the open boundary.
  for (Slot s : allSlots()) {
    const PartAsset* before = one.part("dog", s);
    const PartAsset* after = sub.part("dog", s);
    if (!before) continue;
    INFO(slotName(s));
    REQUIRE(after);
    CHECK(after->skin.quads.size() == 4 * before->skin.quads.size());
    BorderLoops loops;
    for (std::size_t i = 0; i < after->borders.size(); ++i) {
      CHECK(after->borders[i].loop.size() == 2 * before->borders[i].loop.size());
      loops.push_back(after->borders[i].loop);
    }
    const ClosednessReport closed = checkClosedExceptBorders(after->skin, loops);
    INFO(closed.firstProblem);
    CHECK(closed.ok());
  }

  Document d;
  for (Slot s : allSlots()) {
    if (!sub.part("dog", s)) continue;
    PartPlacement p{s, "dog"};
    if (s != Slot::Chest) p.translate = {0.0f, -0.01f, 0.02f};
    d.parts.push_back(p);
  }
  for (Slot s : {Slot::Neck, Slot::Head, Slot::Abdomen, Slot::Tail, Slot::LtUpperArm, Slot::RtUpperArm,
                 Slot::LtForearm, Slot::RtForearm, Slot::LtManus, Slot::RtManus, Slot::LtThigh, Slot::RtThigh,
                 Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes, Slot::RtPes})
    if (d.find(s) && d.find(*proximalSlot(s))) d.connections.push_back({s, *proximalSlot(s)});
  REQUIRE(d.connections.size() == 16);

  Evaluator e(&skinStage);
  const Evaluation ev = e.evaluate(sub, d);
  REQUIRE(ev.state);
  for (const ConnectionStats& st : ev.state->connections) {
    INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
    REQUIRE(st.skin.ran);
    for (const std::string& pr : st.skin.problems) UNSCOPED_INFO(pr);
    CHECK(st.skin.problems.empty());
    const auto kind = borderKind(st.connection.out, st.connection.in);
    REQUIRE(kind);
    CHECK(st.made.seamPairs.size() == 2 * std::size_t(borderVertexCount(*kind)));
  }
  // At the end, after every later connection: each seam pair coincides, nothing is NaN.
  for (const ConnectionStats& st : ev.state->connections) {
    INFO(slotName(st.connection.out) << " -> " << slotName(st.connection.in));
    const PartState& out = *ev.state->part(st.connection.out);
    const PartState& in = *ev.state->part(st.connection.in);
    float worst = 0;
    for (const auto& p : st.made.seamPairs)
      worst = std::max(worst, glm::length(out.skin.positions[p[0]] - in.skin.positions[p[1]]));
    CHECK(worst < 1e-5f);
  }
  for (Slot s : allSlots())
    if (const PartState* p = ev.state->part(s))
      for (const glm::vec3& v : p->skin.positions) REQUIRE((std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)));
}
