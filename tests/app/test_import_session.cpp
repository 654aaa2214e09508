// File > Import animal's headless side (app/editor/model/import_session.h): the import runs on a
// worker thread, again after each change with the newest settings, the window's options are the
// command line's, and Write writes the animal and scans the library again off the UI thread.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "app/editor/model/import_session.h"
#include "io/library.h"
#include "tests/common/temp_dir.h"
#include "tests/io/box_creature.h"

namespace bm::app {
namespace {
namespace fs = std::filesystem;

// Polls as the frame loop does until the session is idle (at most a minute).
void settle(ImportSession& s) {
  for (int i = 0; i < 6000; ++i) {
    s.poll();
    if (!s.busy()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  FAIL("the import did not finish");
}

}  // namespace

TEST_CASE("an id for a new animal is refused when bad or taken", "[import][session]") {
  testutil::TempDir tmp("bm_session");
  Library lib;
  lib.animals.push_back(Animal{});
  lib.animals.back().info.id = "dog";
  lib.animals.back().info.name = "Dog";
  CHECK(newAnimalIdProblem("", lib, tmp.path).find("give the animal an id") == 0);
  CHECK(newAnimalIdProblem("My Dog", lib, tmp.path).find("is not an id") != std::string::npos);
  CHECK(newAnimalIdProblem("dog", lib, tmp.path) == "'dog' is already an animal (Dog): choose another id");
  fs::create_directories(tmp.path / "wolf");
  CHECK(newAnimalIdProblem("wolf", lib, tmp.path).find("already exists") != std::string::npos);
  CHECK(newAnimalIdProblem("fox", lib, tmp.path).empty());
  // An animal folder of another library, loaded or not (a broken one), is taken too.
  fs::create_directories(tmp.path / "other" / "fox");
  std::ofstream(tmp.path / "other" / "fox" / "animal.json") << "{}";
  CHECK(newAnimalIdProblem("fox", lib, tmp.path, {tmp.path / "other"}).find("is already an animal") != std::string::npos);
  CHECK(idFromFileName("/models/Grey Wolf (rigged).glb") == "grey_wolf_rigged");
  CHECK(idFromFileName("---.glb") == "imported");
}

TEST_CASE("the session imports off the calling thread, again with the newest settings, and writes",
          "[import][session]") {
  testutil::TempDir tmp("bm_session");
  const fs::path model = tmp.path / "box.glb";
  std::ofstream(model, std::ios::binary) << testmodel::boxCreatureGlb({});
  std::atomic<int> wakes{0};
  ImportSession s(model, [&] { ++wakes; });
  CHECK(s.id == "box");
  CHECK(s.busy());  // started at once, on its own thread
  settle(s);
  CHECK(wakes.load() >= 1);
  REQUIRE(s.result());
  REQUIRE(s.result()->animal);
  CHECK(s.resultIsCurrent());
  CHECK(s.progress() == 1.0f);
  const std::size_t forearm = s.result()->animal->part(Slot::LtForearm)->skin.quads.size();

  // Two changes while nothing ran: one run, with both.
  s.setCutShift(Slot::RtForearm, 1);  // a right slot names its limb: both sides
  s.setJointSlot("spine.004", Slot::Chest);
  CHECK_FALSE(s.resultIsCurrent());
  CHECK(s.cutShift(Slot::LtForearm) == 1);
  CHECK(s.options().cuts == import::CutShiftEntries{{"LtForearm", 1}});
  CHECK(s.options().map == import::JointMapEntries{{"spine.004", "Chest"}});
  // A sided joint takes its mirror joint with it, to the mirror slot.
  s.setJointSlot("shin.L", Slot::LtThigh);
  CHECK(s.options().map == import::JointMapEntries{{"spine.004", "Chest"}, {"shin.L", "LtThigh"}, {"shin.R", "RtThigh"}});
  s.setJointSlot("shin.R", Slot::RtLowerLeg);
  CHECK(s.options().map == import::JointMapEntries{{"spine.004", "Chest"}, {"shin.L", "LtLowerLeg"}, {"shin.R", "RtLowerLeg"}});
  s.poll();
  REQUIRE(s.busy());
  // A change during a run: that run's result is not current, and the next run follows.
  s.setCutShift(Slot::LtForearm, 0);
  settle(s);
  REQUIRE(s.resultIsCurrent());
  REQUIRE(s.result()->animal);
  CHECK(s.result()->animal->part(Slot::LtForearm)->skin.quads.size() == forearm);
  s.setCutShift(Slot::LtForearm, 1);
  settle(s);
  REQUIRE(s.result()->animal);
  CHECK(s.result()->animal->part(Slot::LtForearm)->skin.quads.size() < forearm);

  // Write: into the library folder, then that folder scanned again, all off this thread.
  s.id = "boxy";
  s.changed();
  CHECK_FALSE(s.write(tmp.path / "lib", {tmp.path / "lib"}));  // not of the current settings yet
  settle(s);
  REQUIRE(s.write(tmp.path / "lib", {tmp.path / "lib"}));
  settle(s);
  REQUIRE(s.written());
  CHECK(s.written()->error.empty());
  CHECK(s.written()->dir == tmp.path / "lib" / "boxy");
  REQUIRE(s.written()->library.library.find("boxy"));
  CHECK(s.written()->library.library.find("boxy")->parts.size() == 17);
  // The animal loads back as written, with the moved cut.
  const io::LoadedAnimal back = io::loadAnimal(tmp.path / "lib" / "boxy");
  CHECK_FALSE(io::hasErrors(back.problems));
  CHECK(back.animal.part(Slot::LtForearm)->skin.quads.size() < forearm);
}

TEST_CASE("a file that is no model says so and is not read again", "[import][session]") {
  testutil::TempDir tmp("bm_session");
  std::ofstream(tmp.path / "junk.glb") << "not a model";
  ImportSession s(tmp.path / "junk.glb", {});
  settle(s);
  CHECK_FALSE(s.model());
  CHECK_FALSE(s.result());
  CHECK(s.readError().find("junk.glb: not a valid glTF file") != std::string::npos);
  s.poll();
  CHECK_FALSE(s.busy());
}

}  // namespace bm::app
