// The front trunk in the editor's model (app/editor/model/second_trunk.h): a man's torso put on a
// whole horse in place of its neck and head, connected, as one undo step; swaps and removal.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "app/editor/model/extra_pair.h"
#include "app/editor/model/second_trunk.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "io/library.h"

using namespace bm;
using namespace bm::app;

namespace {

const Library& animals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

const Slot kTrunk[] = {Slot::Chest2,      Slot::Neck2,      Slot::Head2,     Slot::LtUpperArm3, Slot::LtForearm3,
                       Slot::LtManus3,    Slot::RtUpperArm3, Slot::RtForearm3, Slot::RtManus3};

}  // namespace

TEST_CASE("Front trunk on a whole horse: a man's torso where its neck was, connected, one undo step",
          "[trunk][model]") {
  EditorModel m;
  m.library = &animals();
  REQUIRE(placeWholeAnimal(m, "horse").ok);
  const Document before = m.current.doc;
  const std::size_t undos = m.history.undoCount();
  const CommandResult r = setSecondTrunk(m, "human");
  INFO(r.message);
  REQUIRE(r.ok);
  CHECK(r.message == "Front trunk: Human on the chest's front in place of its neck and head, connected");
  CHECK(m.history.undoCount() == undos + 1);
  const Document& d = m.current.doc;
  CHECK(checkDocument(animals(), d).empty());
  CHECK_FALSE(d.find(Slot::Neck));
  CHECK_FALSE(d.find(Slot::Head));
  for (Slot s : kTrunk) {
    REQUIRE(d.find(s));
    CHECK(d.find(s)->animal == "human");
    CHECK(d.find(s)->snap);
  }
  CHECK(secondTrunkAnimal(m) == "human");
  // Sized by breadth, and its parts with it.
  CHECK(d.find(Slot::Chest2)->scale > 1.1f);
  CHECK(d.find(Slot::Chest2)->scale < 1.6f);
  CHECK(std::fabs(d.find(Slot::Head2)->scale / d.find(Slot::Chest2)->scale - 1) < 0.05f);
  const Evaluation ev = evaluate(animals(), d);
  REQUIRE(ev.state);
  for (const JointCheck& j : ev.joints) {
    INFO(j.name);
    CHECK(j.holds);
  }
  // The torso stands upright above the horse's chest.
  auto centre = [&](Slot s) { return bounds(ev.state->part(s)->skin.positions).centre(); };
  CHECK(centre(Slot::Head2).y > centre(Slot::Chest2).y);
  CHECK(centre(Slot::Chest2).y > centre(Slot::Chest).y);
  // A back pair stays a separate thing: wings on a centaur, then removing them keeps the torso.
  REQUIRE(setExtraPair(m, "eagle").ok);
  REQUIRE(setExtraPair(m, "").ok);
  for (Slot s : kTrunk) CHECK(m.current.doc.find(s));
  // Swapping keeps placements; None removes the trunk and its connections, and undo brings it back.
  REQUIRE(setSecondTrunk(m, "bear").ok);
  CHECK(m.current.doc.find(Slot::Chest2)->animal == "bear");
  REQUIRE(setSecondTrunk(m, "").ok);
  for (Slot s : kTrunk) CHECK_FALSE(m.current.doc.find(s));
  for (const PartConnection& c : m.current.doc.connections) CHECK(slotTrunk(c.out) == 1);
  REQUIRE(undo(m).ok);
  CHECK(m.current.doc.find(Slot::Chest2));
  // No chest: a clear refusal.
  EditorModel empty;
  empty.library = &animals();
  const CommandResult none = setSecondTrunk(empty, "human");
  CHECK_FALSE(none.ok);
  CHECK(none.message == "the front trunk stands on the chest: choose a Chest first");
}
