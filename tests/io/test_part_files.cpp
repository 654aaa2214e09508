// Reading and writing part files: the committed fixture loads cleanly, a written animal reads
// back identical (quads rebuilt exactly), the writer is deterministic, and a .gltf with its
// buffer beside it is read while URIs that leave the folder are refused.
#include "io/library.h"
#include "tests/data/fixture_box.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

namespace {

void requireSamePart(const PartAsset& a, const PartAsset& b) {
  INFO("part " << slotName(a.slot));
  REQUIRE(a.slot == b.slot);
  REQUIRE(a.skin.positions == b.skin.positions);
  REQUIRE(a.skin.quads == b.skin.quads);
  REQUIRE(a.bones.size() == b.bones.size());
  for (size_t i = 0; i < a.bones.size(); ++i) {
    const Bone& x = a.bones[i];
    const Bone& y = b.bones[i];
    INFO("bone " << x.name);
    REQUIRE(x.name == y.name);
    REQUIRE(x.mesh.positions == y.mesh.positions);
    REQUIRE(x.mesh.triangles == y.mesh.triangles);
    REQUIRE(x.binding == y.binding);
    REQUIRE(x.joints.size() == y.joints.size());
    for (size_t j = 0; j < x.joints.size(); ++j) {
      REQUIRE(x.joints[j].name == y.joints[j].name);
      REQUIRE(x.joints[j].vertices == y.joints[j].vertices);
    }
    REQUIRE(x.jointDiameters.size() == y.jointDiameters.size());
    for (size_t j = 0; j < x.jointDiameters.size(); ++j) {
      REQUIRE(x.jointDiameters[j].joint == y.jointDiameters[j].joint);
      REQUIRE(x.jointDiameters[j].diameter == y.jointDiameters[j].diameter);
    }
    REQUIRE(x.targets.size() == y.targets.size());
    for (size_t j = 0; j < x.targets.size(); ++j) {
      REQUIRE(x.targets[j].bone == y.targets[j].bone);
      REQUIRE(x.targets[j].type == y.targets[j].type);
      REQUIRE(x.targets[j].chain == y.targets[j].chain);
      REQUIRE(x.targets[j].templateBone == y.targets[j].templateBone);
      REQUIRE(x.targets[j].joint == y.targets[j].joint);
    }
  }
  REQUIRE(a.locators.size() == b.locators.size());
  for (size_t i = 0; i < a.locators.size(); ++i) {
    REQUIRE(a.locators[i].name == b.locators[i].name);
    REQUIRE(a.locators[i].position == b.locators[i].position);
  }
  REQUIRE(a.borders.size() == b.borders.size());
  for (size_t i = 0; i < a.borders.size(); ++i) {
    REQUIRE(a.borders[i].neighbour == b.borders[i].neighbour);
    REQUIRE(a.borders[i].loop == b.borders[i].loop);
  }
  REQUIRE(a.connections.size() == b.connections.size());
  for (size_t i = 0; i < a.connections.size(); ++i) {
    REQUIRE(a.connections[i].in == b.connections[i].in);
    REQUIRE(a.connections[i].entries.size() == b.connections[i].entries.size());
    for (size_t j = 0; j < a.connections[i].entries.size(); ++j) {
      REQUIRE(a.connections[i].entries[j].out == b.connections[i].entries[j].out);
      REQUIRE(a.connections[i].entries[j].in == b.connections[i].entries[j].in);
    }
  }
}

// Turns <dir>/<Slot>.glb into <Slot>.gltf + a buffer file named `uri` at `bufferPath`.
void splitToGltf(const fs::path& dir, const std::string& slot, const std::string& uri, const fs::path& bufferPath) {
  Glb g = Glb::read(dir / (slot + ".glb"));
  writeText(bufferPath, g.bin);
  g.json["buffers"][0]["uri"] = uri;
  g.json["buffers"][0]["byteLength"] = g.bin.size();
  writeText(dir / (slot + ".gltf"), g.json.dump());
  fs::remove(dir / (slot + ".glb"));
}

}  // namespace

TEST_CASE("the committed fixture loads with all 17 parts and no problems", "[io][library]") {
  io::LoadedAnimal a = io::loadAnimal(fixtureDir());
  INFO(dump(a.problems));
  REQUIRE(a.problems.empty());
  REQUIRE(a.animal.info.id == "fixture_box");
  REQUIRE(a.animal.info.name == "Fixture box");
  REQUIRE(a.animal.info.stance == Stance::Digitigrade);
  REQUIRE(a.animal.parts.size() == 17);
  for (Slot s : allSlots()) REQUIRE(a.animal.part(s) != nullptr);
}

TEST_CASE("a written animal reads back identical, quads rebuilt exactly", "[io][roundtrip]") {
  Animal original = testdata::makeFixtureBox();
  TempDir tmp;
  fs::path dir = tmp.path / "fixture_box";
  io::WriteResult w = io::writeAnimal(original, dir);
  REQUIRE(w.ok);
  io::LoadedAnimal back = io::loadAnimal(dir);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  REQUIRE(back.animal.parts.size() == original.parts.size());
  for (Slot s : allSlots()) {
    REQUIRE(back.animal.part(s));
    requireSamePart(*original.part(s), *back.animal.part(s));
    REQUIRE(back.animal.part(s)->animal == "fixture_box");
  }
  // And writing what was read gives the same bytes again.
  fs::path again = tmp.path / "again" / "fixture_box";
  REQUIRE(io::writeAnimal(back.animal, again).ok);
  for (Slot s : allSlots())
    for (const char* ext : {".glb", ".json"}) {
      std::string name = std::string(slotName(s)) + ext;
      INFO(name);
      REQUIRE(readText(again / name) == readText(dir / name));
    }
}

TEST_CASE("regenerating the fixture gives the committed bytes", "[io][fixture]") {
  TempDir tmp;
  fs::path dir = tmp.path / "fixture_box";
  // The same call as tests/data/make_fixture.cpp.
  REQUIRE(io::writeAnimal(testdata::makeFixtureBox(), dir, R"({"origin": "tests/data/make_fixture.cpp"})").ok);
  std::vector<std::string> made, committed;
  for (const auto& e : fs::directory_iterator(dir)) made.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(fixtureDir())) committed.push_back(e.path().filename().string());
  std::sort(made.begin(), made.end());
  std::sort(committed.begin(), committed.end());
  REQUIRE(made == committed);
  for (const std::string& f : made) {
    INFO(f << " differs from tests/data/animals/fixture_box; regenerate it (tests/data/README.md)");
    REQUIRE(readText(dir / f) == readText(fixtureDir() / f));
  }
}

TEST_CASE("the written glb carries POSITION min/max and the naming of docs/formats.md", "[io][gltf]") {
  Glb g = Glb::read(fixtureDir() / "LtForearm.glb");
  REQUIRE(g.json["asset"]["version"] == "2.0");
  std::vector<std::string> names;
  for (const auto& n : g.json["nodes"]) names.push_back(n["name"].get<std::string>());
  REQUIRE(names.front() == "LtForearm");
  auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  REQUIRE(has("LtForearm/skin"));
  REQUIRE(has("LtForearm/bone/LtRadius"));
  REQUIRE(has("LtForearm/locator/LtRadius/LtCarpal2/connect"));
  REQUIRE(has("LtForearm/locator/frame/pivot"));
  for (const auto& m : g.json["meshes"]) {
    int pos = m["primitives"][0]["attributes"]["POSITION"];
    REQUIRE(g.json["accessors"][pos].contains("min"));
    REQUIRE(g.json["accessors"][pos].contains("max"));
  }
  REQUIRE(g.json["meshes"][0]["primitives"][0]["extras"]["quads"] == true);
}

TEST_CASE("a .gltf with its buffer beside it loads", "[io][gltf]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  splitToGltf(dir, "Head", "Head.bin", dir / "Head.bin");
  io::LoadedAnimal a = io::loadAnimal(dir);
  INFO(dump(a.problems));
  REQUIRE(a.problems.empty());
  REQUIRE(a.animal.part(Slot::Head));
  Animal fresh = testdata::makeFixtureBox();
  requireSamePart(*fresh.part(Slot::Head), *a.animal.part(Slot::Head));
}

TEST_CASE("a glTF buffer URI that leaves the animal's folder is refused", "[io][gltf][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  SECTION("'..'") {
    splitToGltf(dir, "Head", "../Head.bin", tmp.path / "Head.bin");
    io::LoadedAnimal a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.gltf", "buffers[0].uri", "leaves the animal's folder");
    REQUIRE(a.animal.part(Slot::Head) == nullptr);
  }
  SECTION("percent-encoded '..'") {
    splitToGltf(dir, "Head", "%2e%2e/Head.bin", tmp.path / "Head.bin");
    io::LoadedAnimal a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.gltf", "buffers[0].uri", "leaves the animal's folder");
  }
  SECTION("absolute path") {
    splitToGltf(dir, "Head", (tmp.path / "Head.bin").string(), tmp.path / "Head.bin");
    io::LoadedAnimal a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.gltf", "buffers[0].uri", "absolute path");
  }
  SECTION("symbolic link out of the folder") {
    splitToGltf(dir, "Head", "Head.bin", tmp.path / "outside.bin");
    fs::create_symlink(tmp.path / "outside.bin", dir / "Head.bin");
    io::LoadedAnimal a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.gltf", "buffers[0].uri", "symbolic link");
  }
  SECTION("another scheme") {
    splitToGltf(dir, "Head", "file:///etc/passwd", tmp.path / "Head.bin");
    io::LoadedAnimal a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.gltf", "buffers[0].uri", "another location");
  }
}
