// Library discovery and writing: library folders and single animal folders, duplicate ids,
// missing folders, stray files, and what writeAnimal refuses or cleans up.
#include "engine/validate.h"
#include "io/library.h"
#include "tests/data/fixture_box.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

TEST_CASE("loadLibrary finds animals under a library folder and in an animal folder", "[io][library]") {
  io::LoadedLibrary lib = io::loadLibrary({fs::path(BM_TEST_DATA) / "animals"});
  INFO(dump(lib.problems));
  REQUIRE(lib.problems.empty());
  REQUIRE(lib.library.find("fixture_box"));
  REQUIRE(lib.library.animalsWith(Slot::Tail) == std::vector<std::string>{"fixture_box"});
  REQUIRE(lib.dirs.at("fixture_box") == fixtureDir());

  io::LoadedLibrary one = io::loadLibrary({fixtureDir()});
  REQUIRE(one.problems.empty());
  REQUIRE(one.library.animals.size() == 1);
}

TEST_CASE("the same id in two library folders is an error naming both", "[io][library]") {
  TempDir a, b;
  copyFixture(a);
  copyFixture(b);
  io::LoadedLibrary lib = io::loadLibrary({a.path, b.path});
  REQUIRE(lib.library.animals.size() == 1);
  REQUIRE(lib.dirs.at("fixture_box") == a.path / "fixture_box");
  REQUIRE_ERROR(lib.problems, "fixture_box", "", (a.path / "fixture_box").string());
  REQUIRE(lib.problems.front().file == (b.path / "fixture_box").string());
}

TEST_CASE("a missing library folder is reported", "[io][library]") {
  io::LoadedLibrary lib = io::loadLibrary({"/nonexistent/beastmaster/animals"});
  REQUIRE_ERROR(lib.problems, "/nonexistent/beastmaster/animals", "", "not found");
  REQUIRE(lib.library.animals.empty());
}

TEST_CASE("an animal with a bad part keeps its good parts", "[io][library]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  writeText(dir / "Tail.glb", "garbage");
  io::LoadedLibrary lib = io::loadLibrary({tmp.path});
  REQUIRE(hasErrorIn(lib.problems, "fixture_box/Tail.glb"));
  const Animal* a = lib.library.find("fixture_box");
  REQUIRE(a);
  REQUIRE(a->parts.size() == 16);
  REQUIRE(a->part(Slot::Tail) == nullptr);
}

TEST_CASE("part files without their partner, bad ids and stray files", "[io][library]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  fs::remove(dir / "Head.json");
  fs::remove(dir / "Tail.glb");
  writeText(dir / "Leg.glb", "");
  io::LoadedAnimal a = io::loadAnimal(dir);
  REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "", "mesh without a sidecar");
  REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "", "sidecar without a mesh");
  bool warned = false;
  for (const io::Problem& p : a.problems)
    warned |= p.severity == io::Problem::Severity::Warning && p.file == (dir / "Leg.glb").string();
  REQUIRE(warned);

  fs::path bad = tmp.path / "Bad Id";
  fs::copy(fixtureDir(), bad);
  io::LoadedAnimal b = io::loadAnimal(bad);
  REQUIRE_ERROR(b.problems, "Bad Id", "", "not a valid animal id");
  REQUIRE(b.animal.parts.empty());
}

TEST_CASE("writeAnimal refuses an invalid animal and writes nothing", "[io][write]") {
  Animal a = testdata::makeFixtureBox();
  auto neck = std::make_shared<PartAsset>(*a.part(Slot::Neck));
  neck->borders[0].loop.pop_back();
  for (auto& p : a.parts)
    if (p->slot == Slot::Neck) p = neck;
  TempDir tmp;
  io::WriteResult r = io::writeAnimal(a, tmp.path / "x");
  REQUIRE_FALSE(r.ok);
  REQUIRE(r.error.find("Neck.json: borders.Chest") != std::string::npos);
  REQUIRE_FALSE(fs::exists(tmp.path / "x"));
}

TEST_CASE("writeAnimal removes part files of slots the animal no longer has", "[io][write]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  Animal a = testdata::makeFixtureBox();
  a.parts.erase(std::remove_if(a.parts.begin(), a.parts.end(), [](const auto& p) { return p->slot == Slot::Tail; }),
                a.parts.end());
  // The abdomen's connection to the tail stays valid: the tail side is only checked when present.
  REQUIRE(io::writeAnimal(a, dir).ok);
  REQUIRE_FALSE(fs::exists(dir / "Tail.glb"));
  REQUIRE_FALSE(fs::exists(dir / "Tail.json"));
  io::LoadedAnimal back = io::loadAnimal(dir);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  REQUIRE(back.animal.parts.size() == 16);
  for (const auto& e : fs::directory_iterator(dir)) REQUIRE(e.path().extension() != ".tmp");
}

TEST_CASE("writeAnimal embeds measurements and refuses ones that are not a JSON object", "[io][write]") {
  TempDir tmp;
  Animal a = testdata::makeFixtureBox();
  REQUIRE(io::writeAnimal(a, tmp.path / "m", R"({"shoulderHeight": 0.6})").ok);
  REQUIRE(readJson(tmp.path / "m" / "animal.json")["measurements"]["shoulderHeight"] == 0.6);
  io::WriteResult r = io::writeAnimal(a, tmp.path / "n", "[1, 2");
  REQUIRE_FALSE(r.ok);
  REQUIRE(r.error.find("measurements") != std::string::npos);
}

TEST_CASE("Problem::str is 'file: field: message'", "[io][problem]") {
  io::Problem p{io::Problem::Severity::Error, "a/Head.json", "borders.Neck", "missing"};
  REQUIRE(p.str() == "a/Head.json: borders.Neck: missing");
  p.field.clear();
  REQUIRE(p.str() == "a/Head.json: missing");
  p.severity = io::Problem::Severity::Warning;
  REQUIRE(p.str() == "a/Head.json: warning: missing");
  REQUIRE_FALSE(io::hasErrors({p}));
}
