// "A cached evaluation equals a fresh one" (issue 10): long random sequences of the edits an
// artist makes through the editor's commands (move, rotate, scale, snap on and off, swap an
// animal, add and remove parts, connect, the three disconnect modes, delete and reorder
// connections, mirror, length and thickness, undo, redo, a whole animal, the back pair of extra limbs), and after every step the editor's cached
// Evaluator must give exactly what a fresh evaluation of the same document gives, with every
// coordinate finite. BM_CACHE_STEPS=10000 runs the long version (docs/performance.md; under the
// sanitizers, docs/robustness.md).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/model/connect_commands.h"
#include "app/editor/model/extra_pair.h"
#include "app/editor/model/second_trunk.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/common/finite_state.h"
#include "tests/common/same_state.h"

using namespace bm;
using namespace bm::app;

namespace {

const Library& animals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

// Steps run by the test command: enough to pass through every kind of edit a few hundred times
// in about a minute on two cores.
constexpr int kDefaultSteps = 1500;

int stepCount() {
  const char* s = std::getenv("BM_CACHE_STEPS");
  return s ? std::max(1, std::atoi(s)) : kDefaultSteps;
}

struct Driver {
  EditorModel& m;
  std::mt19937 rng;
  std::vector<std::string> ids;

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  std::vector<Slot> placed() const {
    std::vector<Slot> v;
    for (const PartPlacement& p : m.current.doc.parts) v.push_back(p.slot);
    return v;
  }
  std::optional<Slot> anyPlaced() {
    auto v = placed();
    if (v.empty()) return std::nullopt;
    return v[size_t(pick(int(v.size())))];
  }
  const std::string& anyAnimal() { return ids[size_t(pick(int(ids.size())))]; }

  glm::mat4 randomDelta(const glm::vec3& c) {
    const int kind = pick(3);
    glm::mat4 d(1.0f);
    if (kind == 0) return glm::translate(d, glm::vec3(uniform(-0.05f, 0.05f), uniform(-0.05f, 0.05f), uniform(-0.05f, 0.05f)));
    d = glm::translate(d, c);
    if (kind == 1) d = glm::rotate(d, glm::radians(uniform(-20.0f, 20.0f)), glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(0.1f, 1))));
    else d = glm::scale(d, glm::vec3(uniform(0.8f, 1.25f)));
    return glm::translate(d, -c);
  }

  void transform() {
    auto s = anyPlaced();
    if (!s) return;
    const glm::vec3 c = preUserPivot(*m.library, m.current, *s, nullptr);
    commit(m, transformedSnapshot(m.current, *m.library, groupOf(m.current, *s), randomDelta(c), m.mirror), "drag");
  }
  void toggleSnap() {
    auto s = anyPlaced();
    if (!s) return;
    EditorSnapshot next = m.current;
    next.doc.find(*s)->snap = !next.doc.find(*s)->snap;
    commit(m, next, "snap");
  }
  void connect() {
    auto a = anyPlaced();
    if (!a) return;
    std::vector<Slot> ns;
    for (Slot n : neighbours(*a))
      if (m.current.doc.find(n)) ns.push_back(n);
    if (ns.empty()) return;
    selectPart(m, *a, false);
    selectPart(m, ns[size_t(pick(int(ns.size())))], true);
    connectSelection(m);
  }
  void disconnect() {
    auto a = anyPlaced();
    if (!a) return;
    selectPart(m, *a, false);
    const int mode = pick(3);
    if (mode == 0) unlinkSelected(m);
    else if (mode == 1) resetDeformation(m);
    else resetEntirely(m);
  }
  void proportions() {  // Length and Thickness (issue 13 item 2), a head refused as in the panel
    auto s = anyPlaced();
    if (!s) return;
    setProportions(m, *s, pick(3) == 0 ? 1.0f : uniform(0.6f, 1.8f), pick(2) == 0 ? 1.0f : uniform(0.7f, 1.4f));
  }
  void editConnections(bool reorder) {
    auto& cs = m.current.doc.connections;
    if (cs.size() < (reorder ? 2u : 1u)) return;
    EditorSnapshot next = m.current;
    const size_t i = size_t(pick(int(cs.size())));
    if (reorder) std::swap(next.doc.connections[i], next.doc.connections[size_t(pick(int(cs.size())))]);
    else next.doc.connections.erase(next.doc.connections.begin() + long(i));
    commit(m, next, reorder ? "reorder" : "delete connection");
  }
  void step() {
    switch (pick(15)) {
      case 0: case 1: case 2: transform(); break;
      case 3: toggleSnap(); break;
      case 4: if (auto s = anyPlaced()) setPart(m, *s, anyAnimal()); break;
      case 5: setPart(m, allPartSlots()[size_t(pick(kPartSlotCount))], pick(4) == 0 ? std::string() : anyAnimal()); break;
      case 6: case 7: connect(); break;
      case 8: disconnect(); break;
      case 9: editConnections(pick(2) == 0); break;
      case 10: undo(m); break;
      case 11: redo(m); break;
      case 12: if (pick(2) == 0) m.mirror = !m.mirror; else proportions(); break;
      case 13:
        if (const int k = pick(3); k == 0) setExtraPair(m, pick(3) == 0 ? std::string() : anyAnimal());
        else if (k == 1) setSecondTrunk(m, pick(3) == 0 ? std::string() : anyAnimal());
        else transform();
        break;
      default: if (pick(3) == 0) placeWholeAnimal(m, anyAnimal()); else transform(); break;
    }
  }
};

void runSequence(unsigned seed, int steps, SkinStage skin) {
  EditorModel m;
  m.library = &animals();
  Driver d{m, std::mt19937(seed), animals().animalsWith(Slot::Chest)};
  REQUIRE(d.ids.size() >= 3);
  placeWholeAnimal(m, "dog");
  Evaluator cached(skin);
  int differences = 0, evaluated = 0, nonFinite = 0;
  std::string seen, firstNaN;
  for (int i = 0; i < steps; ++i) {
    d.step();
    Evaluation c = cached.evaluate(animals(), m.current.doc);
    Evaluation f = evaluate(animals(), m.current.doc, {}, skin);
    REQUIRE(bool(c.state) == bool(f.state));
    if (!c.state) continue;
    ++evaluated;
    const std::string diff = testutil::stateDifference(*c.state, *f.state);
    if (!diff.empty() && ++differences <= 5) seen += "step " + std::to_string(i) + ": " + diff + "\n";
    if (std::string nan = testutil::firstNonFinite(*c.state); !nan.empty() && nonFinite++ == 0)
      firstNaN = "step " + std::to_string(i) + ": " + nan;
  }
  CHECK(evaluated > steps / 2);
  INFO("seed " << seed << ", first differences:\n" << seen << "first non-finite coordinate: " << firstNaN);
  CHECK(differences == 0);
  CHECK(nonFinite == 0);
}

}  // namespace

TEST_CASE("the editor's cached evaluation equals a fresh one after every random edit", "[cache][random]") {
  runSequence(20261217u, stepCount(), skinStageInteractive);
}

TEST_CASE("with the full skin stage too, as exports evaluate", "[cache][random]") {
  runSequence(7u, std::max(1, stepCount() / 40), skinStage);  // about 0.6 s a step
}

namespace {
// Evaluates after every step with the editor's cache and checks it against a fresh evaluation.
struct CheckedModel {
  EditorModel m;
  Evaluator cached{skinStageInteractive};
  CheckedModel() { m.library = &animals(); }
  std::shared_ptr<const CreatureState> check() {
    Evaluation c = cached.evaluate(animals(), m.current.doc);
    Evaluation f = evaluate(animals(), m.current.doc, {}, skinStageInteractive);
    REQUIRE(c.state);
    REQUIRE(f.state);
    CHECK(testutil::stateDifference(*c.state, *f.state) == "");
    return c.state;
  }
  void open(const char* example) {
    io::LoadedDocument d = io::loadDocument(std::string(BM_ASSETS_DIR) + "/../examples/" + example);
    REQUIRE(d.problems.empty());
    reset(m, &animals(), EditorSnapshot{d.document});
  }
};

size_t boneCount(const CreatureState& s, Slot slot) { return s.part(slot)->bones.size(); }
}  // namespace

TEST_CASE("deleting the first connection of a long-necked dog drops its inserted vertebrae", "[cache]") {
  CheckedModel t;
  t.open("long_necked_dog.beast.json");
  const size_t restNeck = animals().part(t.m.current.doc.find(Slot::Neck)->animal, Slot::Neck)->bones.size();
  REQUIRE(boneCount(*t.check(), Slot::Neck) > restNeck);  // the neck grew
  EditorSnapshot next = t.m.current;
  const auto neckChest = std::find_if(next.doc.connections.begin(), next.doc.connections.end(),
                                      [](const PartConnection& c) { return c.out == Slot::Neck; });
  REQUIRE(neckChest != next.doc.connections.end());
  next.doc.connections.erase(neckChest);
  commit(t.m, next, "delete");
  t.check();
  undo(t.m);
  t.check();
}

TEST_CASE("dragging the griffin's chest 20 times by 2 mm keeps its neck", "[cache]") {
  CheckedModel t;
  t.open("griffin.beast.json");
  const size_t neck = boneCount(*t.check(), Slot::Neck);
  for (int i = 0; i < 20; ++i) {
    const glm::mat4 d = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.002f));
    commit(t.m, transformedSnapshot(t.m.current, animals(), {Slot::Chest}, d, false), "drag");
    t.check();
  }
  CHECK(boneCount(*t.check(), Slot::Neck) == neck);
}

TEST_CASE("removing Head -> Neck and undoing it gives back the same creature", "[cache]") {
  CheckedModel t;
  t.open("griffin.beast.json");
  const auto first = t.check();
  EditorSnapshot next = t.m.current;
  auto& cs = next.doc.connections;
  cs.erase(std::remove_if(cs.begin(), cs.end(), [](const PartConnection& c) {
             return c.joins({Slot::Head, Slot::Neck}) || c.joins({Slot::Neck, Slot::Head});
           }),
           cs.end());
  REQUIRE(cs.size() + 1 == t.m.current.doc.connections.size());
  commit(t.m, next, "delete");
  t.check();
  undo(t.m);
  CHECK(testutil::stateDifference(*t.check(), *first) == "");
}
