// The back pair in the editor's model (app/editor/model/extra_pair.h): a wing pair added to a whole
// animal lands on its sockets at their width, connected, as one undo step; mirror, swaps, removal.
// Widths and places are measured on the placed and evaluated skins, not read from the scales.
#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/model/extra_pair.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "io/library.h"

using namespace bm;
using namespace bm::app;

namespace {

const Library& animals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

const Slot kPair[] = {Slot::LtUpperArm2, Slot::LtForearm2, Slot::LtManus2,
                      Slot::RtUpperArm2, Slot::RtForearm2, Slot::RtManus2};

EditorModel wholeAnimal(const std::string& id) {
  EditorModel m;
  m.library = &animals();
  REQUIRE(placeWholeAnimal(m, id).ok);
  return m;
}

// The distance from the arm's border centre to its socket's, over the socket's radius.
float offSocket(const CreatureState& st, Slot arm) {
  const PartState* a = st.part(arm);
  const PartState* c = st.part(Slot::Chest);
  REQUIRE(a);
  REQUIRE(c);
  const BorderFrame m = borderFrame(a->skin, a->findBorder(Slot::Chest)->loop);
  const BorderFrame s = borderFrame(c->skin, c->findBorder(arm)->loop);
  REQUIRE(m.valid);
  REQUIRE(s.valid);
  return glm::length(m.centre - s.centre) / s.radius;
}

}  // namespace

TEST_CASE("Back pair on a whole animal: six parts on their sockets, at their width, connected, one undo step",
          "[extra][model]") {
  for (const std::string body : {"dog", "horse", "cat"}) {
    INFO(body);
    EditorModel m = wholeAnimal(body);
    const Document before = m.current.doc;
    const std::size_t undos = m.history.undoCount();
    const CommandResult r = setExtraPair(m, "eagle");
    INFO(r.message);
    REQUIRE(r.ok);
    CHECK(m.history.undoCount() == undos + 1);
    CHECK(m.current.doc.parts.size() == before.parts.size() + 6);
    CHECK(m.current.doc.connections.size() == before.connections.size() + 6);
    CHECK(extraPairAnimal(m) == "eagle");
    CHECK(checkDocument(animals(), m.current.doc).empty());
    // Placed: each upper arm's border on its socket and as wide, unless that would make the
    // wings span more than twice the body's length (then they are that size, their root narrower).
    CreatureState placed;
    placeParts(animals(), m.current.doc, placed);
    float lo = 1e9f, hi = -1e9f, back = 1e9f, front = -1e9f;
    for (Slot s : allPartSlots())
      if (const PartState* p = placed.part(s))
        for (const glm::vec3& v : p->skin.positions) {
          if (isExtraSlot(s)) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
          else back = std::min(back, v.z), front = std::max(front, v.z);
        }
    const PartState& chest = *placed.part(Slot::Chest);
    const float apart = glm::length(borderFrame(chest.skin, chest.findBorder(Slot::LtUpperArm2)->loop).centre -
                                    borderFrame(chest.skin, chest.findBorder(Slot::RtUpperArm2)->loop).centre);
    const float span = hi - lo - apart, length = front - back;  // both wings' reach, the back between left out
    CHECK(span < 2.02f * length);
    for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2}) {
      CHECK(offSocket(placed, s) < 1e-3f);
      const PartState& a = *placed.part(s);
      const PartState& c = *placed.part(Slot::Chest);
      const float own = borderFrame(a.skin, a.findBorder(Slot::Chest)->loop).radius;
      const float socket = borderFrame(c.skin, c.findBorder(s)->loop).radius;
      CHECK(own <= socket * 1.001f);
      if (own < socket * 0.999f) CHECK(span > 1.5f * length);  // held to the span, not shrunk otherwise
    }
    // Evaluated: every joint holds and the arms still sit on their sockets.
    const Evaluation ev = evaluate(animals(), m.current.doc);
    REQUIRE(ev.state);
    for (const JointCheck& j : ev.joints) CHECK(j.holds);
    for (Slot s : kPair) CHECK(ev.state->part(s));
    // The rest of the animal is where it was (the pair adds; Stand may lift the whole creature
    // but the pair is above the feet, so it does not).
    for (const PartPlacement& p : before.parts) CHECK(*m.current.doc.find(p.slot) == p);
    REQUIRE(undo(m).ok);
    CHECK(m.current.doc == before);
    REQUIRE(redo(m).ok);
    CHECK(m.current.doc.parts.size() == before.parts.size() + 6);
  }
}

TEST_CASE("the back pair swaps to another animal keeping its place, and None removes it", "[extra][model]") {
  EditorModel m = wholeAnimal("dog");
  REQUIRE(setExtraPair(m, "eagle").ok);
  const Document winged = m.current.doc;
  REQUIRE(setExtraPair(m, "human").ok);
  CHECK(extraPairAnimal(m) == "human");
  CHECK(m.current.doc.connections.size() == winged.connections.size());
  for (Slot s : kPair) CHECK(m.current.doc.find(s)->animal == "human");
  REQUIRE(setExtraPair(m, "").ok);
  CHECK(extraPairAnimal(m).empty());
  for (Slot s : kPair) CHECK_FALSE(m.current.doc.find(s));
  for (const PartConnection& c : m.current.doc.connections) CHECK_FALSE((isExtraSlot(c.out) || isExtraSlot(c.in)));
  CHECK_FALSE(m.current.doc.hasExtraParts());
  // Without a chest there is nothing to hang it from.
  EditorModel empty;
  empty.library = &animals();
  CHECK_FALSE(setExtraPair(empty, "eagle").ok);
}

TEST_CASE("a back-pair part moves with the mirror, and one chosen in its selector attaches and connects",
          "[extra][model]") {
  EditorModel m = wholeAnimal("dog");
  REQUIRE(setExtraPair(m, "eagle").ok);
  const glm::mat4 lift = glm::translate(glm::mat4(1.0f), glm::vec3(0.03f, 0.05f, 0));
  const EditorSnapshot moved = transformedSnapshot(m.current, animals(), {Slot::LtForearm2}, lift, true);
  const PartPlacement& lt = *moved.doc.find(Slot::LtForearm2);
  const PartPlacement& rt = *moved.doc.find(Slot::RtForearm2);
  CHECK(lt.translate != m.current.doc.find(Slot::LtForearm2)->translate);
  CHECK(rt.translate.x == Approx(-lt.translate.x).margin(1e-6));
  CHECK(rt.translate.y == Approx(lt.translate.y).margin(1e-6));
  // Removed in its selector and chosen again: it is attached and connected both ways.
  REQUIRE(setPart(m, Slot::LtUpperArm2, "").ok);
  CHECK_FALSE(m.current.doc.find(Slot::LtUpperArm2));
  REQUIRE(setPart(m, Slot::LtUpperArm2, "bear").ok);
  const PartPlacement* arm = m.current.doc.find(Slot::LtUpperArm2);
  REQUIRE(arm);
  CHECK(arm->attach);
  CHECK(arm->snap);
  int joins = 0;
  for (const PartConnection& c : m.current.doc.connections)
    joins += (c.joins({Slot::LtUpperArm2, Slot::Chest}) || c.joins({Slot::LtForearm2, Slot::LtUpperArm2})) ? 1 : 0;
  CHECK(joins == 2);
  CHECK(checkDocument(animals(), m.current.doc).empty());
  CreatureState placed;
  placeParts(animals(), m.current.doc, placed);
  CHECK(offSocket(placed, Slot::LtUpperArm2) < 1e-3f);
}

TEST_CASE("a back pair keeps its posture when it spreads, and faces its socket when its posture runs into the body",
          "[extra][model]") {
  for (const std::string arms : {"eagle", "dog", "horse", "human", "bear"}) {
    INFO(arms);
    EditorModel m = wholeAnimal("horse");
    REQUIRE(setExtraPair(m, arms).ok);
    CreatureState placed;
    placeParts(animals(), m.current.doc, placed);
    for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2}) {
      const PartState& a = *placed.part(s);
      const PartState& c = *placed.part(Slot::Chest);
      const BorderFrame socket = borderFrame(c.skin, c.findBorder(s)->loop);
      const BorderFrame elbow = borderFrame(a.skin, a.findBorder(*instanceSlot(slotOf(Region::Forearm, slotSide(s)), 2))->loop);
      CHECK(glm::dot(elbow.centre - socket.centre, socket.normal) > 0);  // out of the body, not into it
    }
    if (arms == "eagle") CHECK(m.current.doc.find(Slot::LtUpperArm2)->align == SnapAlign::Posture);
  }
}
