// The command layer behind every editor button, without a window: part selectors, transforms,
// connect and the three disconnect modes, mirror, snap, undo and redo, selection groups.
#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/model/connect_commands.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/evaluation_status.h"
#include "app/editor/model/part_commands.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "tests/app/app_test_util.h"

using namespace bm;
using namespace bm::app;
using namespace bm::apptest;

namespace {
using Fixture = ModelFixture;

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) { return glm::length(a - b) < eps; }
float maxDistance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  if (a.size() != b.size()) return 1e30f;
  float m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a[i] - b[i]));
  return m;
}
}  // namespace

TEST_CASE("choosing an animal imports the part; None removes it and its connections", "[commands]") {
  Fixture f;
  REQUIRE(setPart(f.m, Slot::Chest, "fixture_box").ok);
  REQUIRE(setPart(f.m, Slot::Neck, "fixture_box").ok);
  REQUIRE(f.m.current.doc.find(Slot::Neck));
  f.m.current.doc.connections.push_back({Slot::Neck, Slot::Chest});
  REQUIRE(setPart(f.m, Slot::Neck, "").ok);
  CHECK_FALSE(f.m.current.doc.find(Slot::Neck));
  CHECK(f.m.current.doc.connections.empty());
  CHECK(checkDocument(f.lib.library, f.m.current.doc).empty());
}

TEST_CASE("an animal without the part is refused and nothing changes", "[commands]") {
  Fixture f;
  REQUIRE(setPart(f.m, Slot::Chest, "fixture_box").ok);
  EditorSnapshot before = f.m.current;
  CommandResult r = setPart(f.m, Slot::Tail, "fixture_two");
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("Tail") != std::string::npos);
  CHECK(f.m.current == before);
  CHECK_FALSE(setPart(f.m, Slot::Tail, "no_such_animal").ok);
  CHECK(f.m.history.undoCount() == 1);
}

TEST_CASE("switching a slot to another animal keeps the placement (thesis 4.6)", "[commands]") {
  Fixture f;
  REQUIRE(setPart(f.m, Slot::Head, "fixture_box").ok);
  REQUIRE(setPlacementValues(f.m, Slot::Head, {0.1f, 0.2f, 0.3f}, {10, 20, 30}, 1.5f).ok);
  REQUIRE(setPart(f.m, Slot::Head, "fixture_two").ok);
  const PartPlacement* p = f.m.current.doc.find(Slot::Head);
  REQUIRE(p);
  CHECK(p->animal == "fixture_two");
  CHECK(near(p->translate, {0.1f, 0.2f, 0.3f}));
  CHECK(near(p->rotateDegrees, {10, 20, 30}));
  CHECK(p->scale == Approx(1.5f));
}

TEST_CASE("undo and redo walk whole snapshots; a new step clears redo", "[commands][undo]") {
  Fixture f;
  EditorSnapshot empty = f.m.current;
  setPart(f.m, Slot::Chest, "fixture_box");
  EditorSnapshot one = f.m.current;
  setPart(f.m, Slot::Neck, "fixture_box");
  EditorSnapshot two = f.m.current;
  CHECK(undo(f.m).ok);
  CHECK(f.m.current == one);
  CHECK(undo(f.m).ok);
  CHECK(f.m.current == empty);
  CHECK_FALSE(undo(f.m).ok);
  CHECK(redo(f.m).ok);
  CHECK(redo(f.m).ok);
  CHECK(f.m.current == two);
  CHECK_FALSE(redo(f.m).ok);
  undo(f.m);
  setPart(f.m, Slot::Head, "fixture_box");
  CHECK_FALSE(f.m.history.canRedo());
  std::uint64_t rev = f.m.revision;
  undo(f.m);
  CHECK(f.m.revision > rev);
}

TEST_CASE("a click selects one part, a double-click its connected group; Shift adds in order", "[commands][selection]") {
  Fixture f;
  for (Slot s : {Slot::Head, Slot::Neck, Slot::Chest, Slot::Abdomen}) setPart(f.m, s, "fixture_box");
  f.m.current.doc.connections = {{Slot::Head, Slot::Neck}};
  using Groups = std::vector<std::vector<Slot>>;
  selectPart(f.m, Slot::Head, false);
  CHECK(selectionGroups(f.m) == Groups{{Slot::Head}});  // its connected neck stays unselected
  CHECK(selectionIndexOf(f.m, Slot::Neck) == -1);
  selectGroup(f.m, Slot::Head, false);  // the double-click
  CHECK(selectionGroups(f.m) == Groups{{Slot::Head, Slot::Neck}});
  selectPart(f.m, Slot::Chest, true);
  CHECK(selectionIndexOf(f.m, Slot::Neck) == 0);
  CHECK(selectionIndexOf(f.m, Slot::Chest) == 1);
  CHECK(selectionIndexOf(f.m, Slot::Abdomen) == -1);
  CHECK(selectedPartCount(f.m) == 3);
  selectPart(f.m, Slot::Neck, true);  // Shift-click on a selected group's part: that item goes
  CHECK(f.m.selection == std::vector<Selected>{{Slot::Chest, false}});
  selectPart(f.m, Slot::Chest, true);  // and on a selected part: it goes
  CHECK(f.m.selection.empty());
  selectPart(f.m, Slot::Tail, false);  // no part there: nothing happens
  CHECK(f.m.selection.empty());
}

TEST_CASE("Shift-double-click turns the part just added into its group; no part is in two items", "[commands][selection]") {
  Fixture f;
  for (Slot s : {Slot::Head, Slot::Neck, Slot::Chest, Slot::Abdomen}) setPart(f.m, s, "fixture_box");
  f.m.current.doc.connections = {{Slot::Head, Slot::Neck}, {Slot::Neck, Slot::Chest}};
  using Groups = std::vector<std::vector<Slot>>;
  selectPart(f.m, Slot::Abdomen, false);
  selectPart(f.m, Slot::Neck, true);   // the first click of the double-click
  selectGroup(f.m, Slot::Neck, true);  // the second
  CHECK(f.m.selection == std::vector<Selected>{{Slot::Abdomen, false}, {Slot::Neck, true}});
  CHECK(selectionGroups(f.m) == Groups{{Slot::Abdomen}, {Slot::Head, Slot::Neck, Slot::Chest}});
  // A part first, then the group it is in: the group's item leaves that part to the first.
  selectPart(f.m, Slot::Chest, false);
  selectGroup(f.m, Slot::Head, true);
  CHECK(selectionGroups(f.m) == Groups{{Slot::Chest}, {Slot::Head, Slot::Neck}});
  // A group first, then a part of it (Shift-double-click on it): still one item.
  selectGroup(f.m, Slot::Head, false);
  selectGroup(f.m, Slot::Chest, true);
  CHECK(f.m.selection == std::vector<Selected>{{Slot::Head, true}});
  // Removing a part drops its item; an item whose part an earlier one holds is dropped.
  f.m.selection = {{Slot::Head, true}, {Slot::Chest, false}, {Slot::Abdomen, false}};
  tidySelection(f.m);
  CHECK(f.m.selection == std::vector<Selected>{{Slot::Head, true}, {Slot::Abdomen, false}});
  REQUIRE(setPart(f.m, Slot::Abdomen, "").ok);
  CHECK(f.m.selection == std::vector<Selected>{{Slot::Head, true}});
}

TEST_CASE("Connect: first selected group connects to the second; a clear message when none", "[commands][connect]") {
  Fixture f;
  for (Slot s : {Slot::Head, Slot::Neck, Slot::Chest}) setPart(f.m, s, "fixture_box");
  selectPart(f.m, Slot::Head, false);
  selectPart(f.m, Slot::Chest, true);
  EditorSnapshot before = f.m.current;
  CommandResult bad = connectSelection(f.m);
  CHECK_FALSE(bad.ok);
  CHECK(bad.message.find("no valid connection") != std::string::npos);
  CHECK(f.m.current == before);
  selectPart(f.m, Slot::Neck, false);
  selectPart(f.m, Slot::Chest, true);
  REQUIRE(connectSelection(f.m).ok);
  CHECK(f.m.current.doc.connections == std::vector<PartConnection>{{Slot::Neck, Slot::Chest}});
  selectPart(f.m, Slot::Head, false);
  selectGroup(f.m, Slot::Chest, true);  // the chest's group (a double-click) is now neck + chest
  REQUIRE(connectSelection(f.m).ok);
  CHECK(f.m.current.doc.connections.back() == PartConnection{Slot::Head, Slot::Neck});
  CHECK(checkDocument(f.lib.library, f.m.current.doc).empty());
  CHECK_FALSE(connectSelection(f.m).ok);  // one item selected now
}

TEST_CASE("Connect with single parts: exactly the first part connects to the second", "[commands][connect][selection]") {
  Fixture f;
  for (Slot s : {Slot::Chest, Slot::LtUpperArm, Slot::LtForearm, Slot::Neck}) setPart(f.m, s, "fixture_box");
  f.m.current.doc.connections = {{Slot::LtForearm, Slot::LtUpperArm}};
  // The forearm alone does not border the chest: no connection, though its group's upper arm would.
  selectPart(f.m, Slot::LtForearm, false);
  selectPart(f.m, Slot::Chest, true);
  const EditorSnapshot before = f.m.current;
  CommandResult r = connectSelection(f.m);
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("no valid connection between Left forearm and Chest") != std::string::npos);
  CHECK(r.message.find("In their groups the Left upper arm borders the Chest") != std::string::npos);
  CHECK(f.m.current == before);
  // The upper arm, a part of that group, connects itself: only it deforms, its forearm follows.
  selectPart(f.m, Slot::LtUpperArm, false);
  selectPart(f.m, Slot::Chest, true);
  r = connectSelection(f.m);
  REQUIRE(r.ok);
  CHECK(f.m.current.doc.connections.back() == PartConnection{Slot::LtUpperArm, Slot::Chest});
  CHECK(r.message.find("Left upper arm now deforms to meet Chest") != std::string::npos);
  CHECK(f.m.selection == std::vector<Selected>{{Slot::LtUpperArm, false}});
  // The chest's part selected first: it is the one that would deform (towards the neck).
  selectPart(f.m, Slot::Neck, false);
  selectPart(f.m, Slot::Chest, true);
  REQUIRE(connectSelection(f.m).ok);
  CHECK(f.m.current.doc.connections.back() == PartConnection{Slot::Neck, Slot::Chest});
  CHECK(f.m.history.undoLabel() == "connected Neck to Chest");
}

TEST_CASE("status lines and undo labels name parts as people read them", "[commands][names]") {
  Fixture f;
  CHECK(slotDisplayName(Slot::LtUpperArm) == "Left upper arm");
  CHECK(slotDisplayName(Slot::RtPes) == "Right pes (foot)");
  CHECK(slotDisplayName(Slot::Chest) == "Chest");
  CommandResult r = setPart(f.m, Slot::LtUpperArm, "fixture_two");
  REQUIRE(r.ok);
  CHECK(r.message == "Left upper arm: Fixture box");  // the animal's name, not its folder
  CHECK(f.m.history.undoLabel() == "Left upper arm: Fixture box");
  CHECK(partDisplayName(f.m.library, f.m.current.doc, Slot::LtUpperArm) == "Left upper arm: Fixture box");
  CHECK(partDisplayName(f.m.library, f.m.current.doc, Slot::Head) == "Head");  // nothing placed
  CHECK(animalDisplayName(f.m.library, "no_such") == "no_such");
  setPart(f.m, Slot::Chest, "fixture_box");
  setPart(f.m, Slot::LtForearm, "fixture_box");
  f.m.current.doc.connections = {{Slot::LtUpperArm, Slot::Chest}};
  selectPart(f.m, Slot::LtForearm, false);
  selectGroup(f.m, Slot::Chest, true);
  CHECK(selectionSentence(f.m) ==
        "selected Left forearm: Fixture box, then the group of Chest: Fixture box (Chest and Left upper arm)");
  clearSelection(f.m);
  CHECK(selectionSentence(f.m) == "selection cleared");
  REQUIRE(setPlacementValues(f.m, Slot::Chest, {0, 0.1f, 0}, {0, 0, 0}, 1).ok);
  CHECK(f.m.history.undoLabel() == "transform Chest: Fixture box");
  // No internal slot name in anything said about a refused connection either.
  selectPart(f.m, Slot::LtForearm, false);
  selectPart(f.m, Slot::Chest, true);
  const std::string said = connectSelection(f.m).message;
  CHECK(said.find("LtForearm") == std::string::npos);
  CHECK(said.find("LtUpperArm") == std::string::npos);
}

TEST_CASE("mirror repeats Connect and part choices on the other side", "[commands][mirror]") {
  Fixture f;
  f.m.mirror = true;
  setPart(f.m, Slot::Chest, "fixture_box");
  setPart(f.m, Slot::LtUpperArm, "fixture_box");
  CHECK(f.m.current.doc.find(Slot::RtUpperArm));
  selectPart(f.m, Slot::LtUpperArm, false);
  selectPart(f.m, Slot::Chest, true);
  REQUIRE(connectSelection(f.m).ok);
  CHECK(f.m.current.doc.connections ==
        std::vector<PartConnection>{{Slot::LtUpperArm, Slot::Chest}, {Slot::RtUpperArm, Slot::Chest}});
  selectPart(f.m, Slot::LtUpperArm, false);
  REQUIRE(resetDeformation(f.m).ok);
  CHECK(f.m.current.doc.connections.empty());
  setPlacementValues(f.m, Slot::LtUpperArm, {0.1f, 0.2f, 0.3f}, {5, 6, 7}, 1.0f);
  const PartPlacement* rt = f.m.current.doc.find(Slot::RtUpperArm);
  CHECK(near(rt->translate, {-0.1f, 0.2f, 0.3f}));
  CHECK(near(rt->rotateDegrees, {5, -6, -7}));
}

TEST_CASE("disconnect modes: unlink keeps the shape, reset deformation keeps the placement, reset entirely", "[commands][disconnect]") {
  Fixture f;
  for (Slot s : {Slot::Head, Slot::Neck, Slot::Chest}) setPart(f.m, s, "fixture_box");
  setPlacementValues(f.m, Slot::Neck, {0, 0.05f, 0.02f}, {0, 0, 10}, 1.1f);
  f.m.current.doc.connections = {{Slot::Neck, Slot::Chest}, {Slot::Head, Slot::Neck}};
  Evaluation connected = evaluate(f.lib.library, f.m.current.doc);
  REQUIRE(connected.state);

  SECTION("unlink: connections kept, groups split, shape unchanged") {
    selectPart(f.m, Slot::Neck, false);
    REQUIRE(unlinkSelected(f.m).ok);
    CHECK(f.m.current.doc.connections.size() == 2);
    CHECK(groupOf(f.m.current, Slot::Neck) == std::vector<Slot>{Slot::Neck});
    CHECK(groupOf(f.m.current, Slot::Head) == std::vector<Slot>{Slot::Head});
    Evaluation after = evaluate(f.lib.library, f.m.current.doc);
    // Unlinking replaces the neck's snap by the place it gave: float rounding only.
    CHECK(maxDistance(after.state->part(Slot::Neck)->skin.positions, connected.state->part(Slot::Neck)->skin.positions) <
          1e-5f);
    CHECK_FALSE(unlinkSelected(f.m).ok);  // nothing left to unlink
  }
  SECTION("unlinked, both parts move freely and the neck keeps its deformed shape (thesis 4.6)") {
    selectPart(f.m, Slot::Neck, false);
    REQUIRE(unlinkSelected(f.m).ok);
    const Evaluation unlinked = evaluate(f.lib.library, f.m.current.doc);
    const std::vector<glm::vec3>& shape = unlinked.state->part(Slot::Neck)->skin.positions;
    // The chest moves away: the neck stays where it is, deformed as it was.
    f.m.current.doc.find(Slot::Chest)->translate += glm::vec3(0.3f, 0, 0);
    Evaluation chestMoved = evaluate(f.lib.library, f.m.current.doc);
    CHECK(maxDistance(chestMoved.state->part(Slot::Neck)->skin.positions, shape) < 1e-5f);
    // The neck moves: its deformed shape moves with it, rigidly (it does not stretch back).
    f.m.current.doc.find(Slot::Neck)->translate += glm::vec3(0, 0.2f, 0);
    Evaluation neckMoved = evaluate(f.lib.library, f.m.current.doc);
    std::vector<glm::vec3> shifted = shape;
    for (glm::vec3& p : shifted) p += glm::vec3(0, 0.2f, 0);
    CHECK(maxDistance(neckMoved.state->part(Slot::Neck)->skin.positions, shifted) < 1e-5f);
    // Connect again: the connection is linked anew and runs from where the parts are now.
    selectPart(f.m, Slot::Neck, false);
    selectPart(f.m, Slot::Chest, true);
    REQUIRE(connectSelection(f.m).ok);
    int linkedNeckChest = 0;
    for (const PartConnection& c : f.m.current.doc.connections) {
      CHECK_FALSE((c.joins({Slot::Neck, Slot::Chest}) && c.unlinked));
      linkedNeckChest += c.joins({Slot::Neck, Slot::Chest}) && !c.unlinked;
    }
    CHECK(linkedNeckChest == 1);
  }
  SECTION("reset deformation: the connection it is out of goes, the placement stays") {
    selectPart(f.m, Slot::Neck, false);
    REQUIRE(resetDeformation(f.m).ok);
    CHECK(f.m.current.doc.connections == std::vector<PartConnection>{{Slot::Head, Slot::Neck}});
    CHECK(f.m.current.doc.find(Slot::Neck)->scale == Approx(1.1f));
    CHECK_FALSE(resetDeformation(f.m).ok);
  }
  SECTION("reset entirely: placement back to as imported too") {
    REQUIRE(setProportions(f.m, Slot::Neck, 1.4f, 0.8f).ok);
    selectPart(f.m, Slot::Neck, false);
    REQUIRE(resetEntirely(f.m).ok);
    const PartPlacement* n = f.m.current.doc.find(Slot::Neck);
    CHECK(n->translate == glm::vec3(0));
    CHECK(n->rotateDegrees == glm::vec3(0));
    CHECK(n->scale == 1.0f);
    CHECK(n->length == 1.0f);
    CHECK(n->thickness == 1.0f);
    CHECK(undo(f.m).ok);
    CHECK(f.m.current.doc.connections.size() == 2);
  }
}

TEST_CASE("a gizmo delta moves every part of the group rigidly about its pivot", "[commands][transform]") {
  Fixture f;
  setPart(f.m, Slot::Neck, "fixture_box");
  setPart(f.m, Slot::Chest, "fixture_box");
  setPlacementValues(f.m, Slot::Neck, {0.1f, 0, 0}, {0, 30, 0}, 1.2f);
  Evaluation before = evaluate(f.lib.library, f.m.current.doc);
  glm::mat4 delta = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, -0.2f, 0.1f)) *
                    glm::rotate(glm::mat4(1.0f), glm::radians(40.0f), glm::normalize(glm::vec3(1, 2, 3))) *
                    glm::scale(glm::mat4(1.0f), glm::vec3(0.8f));
  EditorSnapshot moved = transformedSnapshot(f.m.current, f.lib.library, {Slot::Neck, Slot::Chest}, delta, false);
  Evaluation after = evaluate(f.lib.library, moved.doc);
  for (Slot s : {Slot::Neck, Slot::Chest}) {
    const auto& a = before.state->part(s)->skin.positions;
    const auto& b = after.state->part(s)->skin.positions;
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(near(glm::vec3(delta * glm::vec4(a[i], 1)), b[i], 1e-4f));
  }
}

TEST_CASE("Euler degrees round trip through placementMatrix", "[commands][transform]") {
  for (glm::vec3 e : {glm::vec3(10, 20, 30), glm::vec3(-80, 45, 170), glm::vec3(0, 89.9f, 0), glm::vec3(0, 0, 0)}) {
    PartPlacement p;
    p.rotateDegrees = e;
    glm::mat3 r(placementMatrix(p, glm::vec3(0)));
    PartPlacement q;
    q.rotateDegrees = eulerDegreesXYZ(r);
    glm::mat3 r2(placementMatrix(q, glm::vec3(0)));
    for (int c = 0; c < 3; ++c) CHECK(glm::length(r[c] - r2[c]) < 1e-3f);
  }
}

TEST_CASE("snap to socket: a new part lands with its border on its neighbour's", "[commands][snap]") {
  Fixture f;
  f.m.snapToSocket = true;
  setPart(f.m, Slot::Chest, "fixture_box");
  setPlacementValues(f.m, Slot::Chest, {0.3f, 0.1f, 0}, {0, 25, 0}, 1.0f);
  REQUIRE(setPart(f.m, Slot::Neck, "fixture_box").ok);
  Evaluation e = evaluate(f.lib.library, f.m.current.doc);
  REQUIRE(e.state);
  const PartState* neck = e.state->part(Slot::Neck);
  const PartState* chest = e.state->part(Slot::Chest);
  BorderFrame nb = borderFrame(neck->skin, neck->findBorder(Slot::Chest)->loop);
  BorderFrame cb = borderFrame(chest->skin, chest->findBorder(Slot::Neck)->loop);
  CHECK(glm::length(nb.centre - cb.centre) < 1e-3f);
  CHECK(glm::dot(nb.normal, cb.normal) < -0.99f);
}

TEST_CASE("live re-connection applies when a drag separates connected parts", "[commands][live]") {
  EditorSnapshot s;
  s.doc.connections = {{Slot::Head, Slot::Neck}};
  CHECK(dragTouchesConnections(s, {Slot::Head}));
  CHECK_FALSE(dragTouchesConnections(s, {Slot::Head, Slot::Neck}));
  CHECK_FALSE(dragTouchesConnections(s, {Slot::Chest}));
}

TEST_CASE("the status line names joints left open and the rules' warnings", "[commands][status]") {
  Evaluation ev;
  CHECK(evaluationWarning(ev).empty());
  ev.joints = {{0, "LtHumerus -> LtScapula", 0.0f, 0.002f, false}, {1, "Cervical07 -> Thoracic01", 0.03f, 0.03f, true}};
  const std::string w = evaluationWarning(ev);
  CHECK(w.find("LtHumerus -> LtScapula open by 2.0 mm") != std::string::npos);
  CHECK(w.find("Cervical07") == std::string::npos);
  for (int i = 0; i < 4; ++i) ev.joints.push_back({2, "J" + std::to_string(i), 0.0f, 0.01f, false});
  CHECK(evaluationWarning(ev).find("and 3 more joints open") != std::string::npos);
}

TEST_CASE("Length and Thickness set one part, the mirror side in mirror mode, as one undo step", "[commands][proportions]") {
  Fixture f;
  for (Slot s : {Slot::Chest, Slot::Head, Slot::LtThigh, Slot::RtThigh}) REQUIRE(setPart(f.m, s, "fixture_box").ok);
  const std::size_t undos = f.m.history.undoCount();
  const EditorSnapshot before = f.m.current;
  f.m.mirror = true;
  const CommandResult r = setProportions(f.m, Slot::LtThigh, 1.5f, 1.2f);
  REQUIRE(r.ok);
  CHECK(r.message.find("length x1.50, thickness x1.20") != std::string::npos);
  for (Slot s : {Slot::LtThigh, Slot::RtThigh}) {
    CHECK(f.m.current.doc.find(s)->length == 1.5f);
    CHECK(f.m.current.doc.find(s)->thickness == 1.2f);
  }
  CHECK(f.m.history.undoCount() == undos + 1);
  CHECK(undo(f.m).ok);
  CHECK(f.m.current == before);
  // Out of range and the head are refused, nothing changes.
  CHECK_FALSE(setProportions(f.m, Slot::LtThigh, 5.0f, 1.0f).ok);
  const CommandResult head = setProportions(f.m, Slot::Head, 1.2f, 1.0f);
  CHECK_FALSE(head.ok);
  CHECK(head.message.find("skull") != std::string::npos);
  CHECK(f.m.current == before);
  f.m.mirror = false;
  REQUIRE(setProportions(f.m, Slot::LtThigh, 2.0f, 1.0f).ok);
  CHECK(checkDocument(f.lib.library, f.m.current.doc).empty());
  CHECK(f.m.current.doc.find(Slot::RtThigh)->length == 1.0f);
}
