#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/evaluate.h"
#include "engine/rules/spine_curve.h"
#include "engine/rules/vertebra_curve.h"
#include "synthetic.h"

using namespace bm;

namespace {
Document spineDoc(Slot out, Slot in, glm::vec3 t) {
  Document d;
  d.parts.push_back({Slot::Chest, "synth"});
  d.parts.push_back({Slot::Neck, "synth"});
  d.parts.push_back({Slot::Head, "synth"});
  d.find(out)->translate = t;
  d.connections.push_back({out, in});
  return d;
}

std::vector<const BoneState*> cervicals(const PartState& neck) {
  std::vector<const BoneState*> v;
  for (const BoneState& b : neck.bones) v.push_back(&b);
  std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return v;
}
}  // namespace

TEST_CASE("spine curve: arc length by table, points and tangents", "[rules][typeB]") {
  SpineCurve c({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}});
  CHECK(c.length() == Approx(2.0f).epsilon(1e-3));
  CHECK(c.pointAt(0.5f).z == Approx(0.5f).epsilon(1e-3));
  CHECK(c.tangentAt(1.0f).z == Approx(1.0f).epsilon(1e-3));
  CHECK(c.pointAt(3.0f).z == Approx(3.0f).epsilon(1e-3));  // straight beyond the end
  SpineCurve bend({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  CHECK(bend.length() > 2.0f * 0.99f);
  CHECK(glm::length(bend.pointAt(bend.lengthAtPoint(1)) - glm::vec3(1, 0, 0)) < 1e-4f);
}

TEST_CASE("type B: a neck pulled away gains vertebrae that fill the curve evenly", "[rules][typeB]") {
  Library lib = test::synthLibrary();
  Evaluation ev = evaluate(lib, spineDoc(Slot::Neck, Slot::Chest, {0, 0.05f, 0.3f}));
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  CHECK(st.made.vertebraeAdded >= 4);
  CHECK(st.made.vertebraeAdded <= 6);
  CHECK(st.made.vertebraeRemoved == 0);
  const PartState& neck = *ev.state->part(Slot::Neck);
  CHECK(neck.bones.size() == 7u + size_t(st.made.vertebraeAdded));
  // Names stay a clean series, spacing is even, and the last vertebra meets the chest.
  auto c = cervicals(neck);
  std::vector<float> gaps;
  for (size_t i = 0; i + 1 < c.size(); ++i) gaps.push_back(glm::length(vertebraPoint(*c[i + 1]) - vertebraPoint(*c[i])));
  float mn = *std::min_element(gaps.begin(), gaps.end()), mx = *std::max_element(gaps.begin(), gaps.end());
  CHECK(mx / mn < 1.15f);
  const PartState& chest = *ev.state->part(Slot::Chest);
  float toChest = glm::length(vertebraPoint(*c.back()) - vertebraPoint(*chest.findBone("Thoracic01")));
  CHECK(toChest == Approx(mx).epsilon(0.15));
  // Vertebrae keep their size.
  for (const BoneState* b : c) CHECK(vertebraLength(*b) == Approx(0.05f).epsilon(1e-3));
  // The in part is untouched.
  const PartAsset* restChest = lib.part("synth", Slot::Chest);
  for (size_t i = 0; i < chest.bones.size(); ++i) CHECK(chest.bones[i].mesh.positions == restChest->bones[i].mesh.positions);
}

TEST_CASE("type B: a neck pushed into the chest loses vertebrae", "[rules][typeB]") {
  Library lib = test::synthLibrary();
  // C1 ends up 0.22 m from T1: room for about 3.5 of the 7 cervicals.
  Evaluation ev = evaluate(lib, spineDoc(Slot::Neck, Slot::Chest, {0, 0, -0.2f}));
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  CHECK(st.made.vertebraeRemoved >= 3);
  CHECK(st.made.vertebraeRemoved <= 4);
  CHECK(st.made.vertebraeAdded == 0);
  CHECK(ev.state->part(Slot::Neck)->bones.size() == 7u - size_t(st.made.vertebraeRemoved));
}

TEST_CASE("type B to the head: vertebrae run to the skull base; the skull never moves", "[rules][typeB]") {
  Library lib = test::synthLibrary();
  Document d = spineDoc(Slot::Neck, Slot::Head, glm::vec3(0));
  d.find(Slot::Head)->translate = {0, 0.1f, 0.25f};
  Evaluation ev = evaluate(lib, d);
  REQUIRE(ev.state);
  CHECK(ev.state->connections[0].made.vertebraeAdded >= 3);
  const PartState& head = *ev.state->part(Slot::Head);
  const PartAsset* rest = lib.part("synth", Slot::Head);
  for (size_t i = 0; i < rest->bones[0].mesh.positions.size(); ++i)
    CHECK(head.bones[0].mesh.positions[i] == rest->bones[0].mesh.positions[i] + glm::vec3(0, 0.1f, 0.25f));
  // Head -> Neck (type 4): the skull stays, the neck's vertebrae run to it.
  Document d4 = d;
  d4.connections = {{Slot::Head, Slot::Neck}};
  Evaluation ev4 = evaluate(lib, d4);
  REQUIRE(ev4.state);
  CHECK(ev4.state->connections[0].made.vertebraeAdded >= 3);
  CHECK(ev4.state->part(Slot::Head)->bones[0].mesh.positions == head.bones[0].mesh.positions);
}

TEST_CASE("evaluation is deterministic and the cache reruns only what changed", "[evaluate]") {
  Library lib = test::synthLibrary();
  Document d = spineDoc(Slot::Neck, Slot::Chest, {0, 0.05f, 0.3f});
  d.parts.push_back({Slot::LtUpperArm, "synth"});
  PartPlacement f{Slot::LtForearm, "synth"};
  f.translate = {0, -0.1f, 0};
  d.parts.push_back(f);
  d.connections.push_back({Slot::LtForearm, Slot::LtUpperArm});
  Evaluator e;
  Evaluation a = e.evaluate(lib, d);
  REQUIRE(a.state);
  CHECK(a.connectionsRun == 2);
  Evaluation again = e.evaluate(lib, d);
  CHECK(again.connectionsRun == 0);
  // Moving the forearm re-runs only the second connection.
  d.find(Slot::LtForearm)->translate = {0, -0.2f, 0};
  Evaluation b = e.evaluate(lib, d);
  CHECK(b.connectionsRun == 1);
  Evaluation fresh = evaluate(lib, d);
  for (Slot s : {Slot::Neck, Slot::LtForearm}) {
    const PartState* x = b.state->part(s);
    const PartState* y = fresh.state->part(s);
    REQUIRE(x->bones.size() == y->bones.size());
    for (size_t i = 0; i < x->bones.size(); ++i) CHECK(x->bones[i].mesh.positions == y->bones[i].mesh.positions);
  }
  // Bad documents come back as problems naming the entry, with no state.
  Document bad = d;
  bad.connections.push_back({Slot::Head, Slot::Chest});
  Evaluation ev = e.evaluate(lib, bad);
  CHECK_FALSE(ev.state);
  REQUIRE_FALSE(ev.problems.empty());
  CHECK(ev.problems[0].field.find("connections[2]") == 0);
}

TEST_CASE("type B: a neck that gains over a hundred vertebrae names every one, in spine order", "[rules][typeB]") {
  Library lib = test::synthLibrary();
  // About 8 m of neck at 6 cm spacing: the bound of 200 insertions is not reached.
  Evaluation ev = evaluate(lib, spineDoc(Slot::Neck, Slot::Chest, {0, 0, 8.0f}));
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  REQUIRE(st.made.vertebraeAdded > 100);
  CHECK(st.made.vertebraeAdded < 200);
  const PartState& neck = *ev.state->part(Slot::Neck);
  const std::vector<std::string> names = neck.boneNames();
  for (const std::string& n : names) {
    INFO(n);
    CHECK(checkBoneName(n, Slot::Neck).empty());  // parseable and canonical
  }
  // One name per vertebra, and the series expands head to chest (index grows towards the chest).
  const std::vector<std::string> series = expandSeries("Cervical", names);
  REQUIRE(series.size() == neck.bones.size());
  for (size_t i = 0; i < series.size(); ++i) CHECK(series[i] == formatBoneName({Side::Center, BoneBase::Cervical, int(i) + 1, -1}));
  for (size_t i = 0; i + 1 < series.size(); ++i)
    CHECK(vertebraPoint(*neck.findBone(series[i])).z > vertebraPoint(*neck.findBone(series[i + 1])).z);
}
