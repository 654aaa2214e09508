// Issue 11, items 1, 4 and 5: the documented limits (docs/formats.md), each at and just past its
// value, and what the glTF format forbids. Each case is the fixture with one thing changed.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <functional>

#include "engine/document.h"
#include "engine/validate.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

namespace {

io::LoadedAnimal editGlb(const TempDir& tmp, const std::string& file, const std::function<void(Glb&)>& edit) {
  fs::path dir = copyFixture(tmp);
  Glb g = Glb::read(dir / file);
  edit(g);
  g.write(dir / file);
  return io::loadAnimal(dir);
}

// A one-part document with `edit` applied to its part, loaded back.
io::LoadedDocument documentWith(const TempDir& tmp, const std::function<void(Json&)>& edit) {
  Json part = {{"slot", "Chest"}, {"animal", "fixture_box"}};
  edit(part);
  Json doc = {{"format", "beastmaster-creature"}, {"version", 1}, {"parts", Json::array({part})}};
  fs::path file = tmp.path / "d.beast.json";
  writeJson(file, doc);
  return io::loadDocument(file);
}

void setFloat(std::string& bin, size_t at, float v) { std::memcpy(&bin[at], &v, 4); }

// Rewrites accessor 0's min/max (POSITION, tightly packed at the start of view 0) from the data.
void refreshBounds(Glb& g) {
  Json& acc = g.json["accessors"][0];
  size_t base = g.json["bufferViews"][0].value("byteOffset", 0);
  for (int k = 0; k < 3; ++k) {
    float lo = 0, hi = 0;
    for (int i = 0; i < acc["count"].get<int>(); ++i) {
      float v;
      std::memcpy(&v, &g.bin[base + 12 * size_t(i) + 4 * size_t(k)], 4);
      lo = i == 0 ? v : std::min(lo, v);
      hi = i == 0 ? v : std::max(hi, v);
    }
    acc["min"][k] = double(lo);
    acc["max"][k] = double(hi);
  }
}

const io::LoadedLibrary& fixtureLibrary() {
  static io::LoadedLibrary lib = io::loadLibrary({fixtureDir()});
  return lib;
}

}  // namespace

// ---- Item 1: coordinates -------------------------------------------------------------------

TEST_CASE("part coordinates are accepted up to 100 m and refused just past it", "[io][limits]") {
  TempDir tmp;
  for (float x : {100.0f, -100.0f, 100.01f, 3e38f}) {
    auto a = editGlb(tmp, "Tail.glb", [&](Glb& g) {
      setFloat(g.bin, 0, x);  // skin vertex 0's x (the POSITION view starts the buffer)
      refreshBounds(g);
    });
    INFO("x = " << x << "\n" << dump(a.problems));
    if (std::fabs(x) <= kMaxPartCoordinateMetres) {
      REQUIRE_FALSE(hasErrorIn(a.problems, "fixture_box/Tail.glb"));
      REQUIRE(a.animal.part(Slot::Tail) != nullptr);
    } else {
      REQUIRE_ERROR(a.problems, "fixture_box/Tail.glb", "Tail/skin.POSITION[0]", "beyond 100 m");
      REQUIRE(a.animal.part(Slot::Tail) == nullptr);
    }
    fs::remove_all(tmp.path / "fixture_box");
  }
}

TEST_CASE("a locator past the coordinate limit is refused", "[io][limits]") {
  TempDir tmp;
  auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["nodes"][4]["translation"] = {0, 1e20, 0}; });
  REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "Head/locator/frame/pivot.translation", "beyond 100 m");
}

TEST_CASE("document placements are accepted at their limits and refused just past them", "[io][limits]") {
  TempDir tmp;
  struct Case {
    const char* key;
    Json at, past;
    const char* field;
  };
  for (const Case& c : {Case{"translate", {1000, -1000, 0}, {0, 1000.001, 0}, "parts[0].translate[1]"},
                        Case{"translate", {0, 0, 0}, {1e20, 0, 0}, "parts[0].translate[0]"},
                        Case{"rotate", {36000, 0, -36000}, {0, 0, -36000.01}, "parts[0].rotate[2]"},
                        Case{"scale", 1000, 1000.001, "parts[0].scale"},
                        Case{"scale", 0.001, 0.00099, "parts[0].scale"}}) {
    INFO(c.key << " at " << c.at.dump() << ", past " << c.past.dump());
    io::LoadedDocument ok = documentWith(tmp, [&](Json& p) { p[c.key] = c.at; });
    INFO(dump(ok.problems));
    REQUIRE(ok.problems.empty());
    REQUIRE(checkDocument(fixtureLibrary().library, ok.document).empty());
    io::LoadedDocument bad = documentWith(tmp, [&](Json& p) { p[c.key] = c.past; });
    REQUIRE_ERROR(bad.problems, "d.beast.json", c.field, "expected");
    REQUIRE(bad.document.parts.empty());
  }
}

TEST_CASE("checkDocument refuses placements past the limits, as the editor's evaluation needs", "[engine][limits]") {
  Document d;
  PartPlacement p;
  p.animal = "fixture_box";
  p.translate = {0, 0, 1e20f};
  d.parts = {p};
  auto problems = checkDocument(fixtureLibrary().library, d);
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0].field == "parts[0].translate[2]");
  d.parts[0].translate = glm::vec3(0);
  d.parts[0].scale = 1e-30f;
  problems = checkDocument(fixtureLibrary().library, d);
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0].field == "parts[0].scale");
  d.parts[0].scale = 1;
  d.parts[0].rotateDegrees.x = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(checkDocument(fixtureLibrary().library, d).at(0).field == "parts[0].rotate[0]");
}

// ---- Item 4: counts and sizes --------------------------------------------------------------

TEST_CASE("10,000 duplicate connections are checked in linear time and reported in a capped list", "[engine][limits]") {
  Document d;
  for (Slot s : {Slot::Chest, Slot::Neck}) {
    PartPlacement p;
    p.slot = s;
    p.animal = "fixture_box";
    d.parts.push_back(p);
  }
  d.connections.assign(10000, PartConnection{Slot::Neck, Slot::Chest});
  auto start = std::chrono::steady_clock::now();
  auto problems = checkDocument(fixtureLibrary().library, d);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(seconds < 1.0);
  REQUIRE(problems.size() == kMaxDocumentProblems + 1);
  REQUIRE(problems[0].field == "connections[1]");
  REQUIRE(problems.back().message.find("and 9949 more problem(s)") != std::string::npos);
}

TEST_CASE("a document holds at most 31 connections and 32 parts (the second trunk's included)", "[io][limits]") {
  TempDir tmp;
  fs::path file = tmp.path / "d.beast.json";
  Json doc = {{"format", "beastmaster-creature"}, {"version", 1}, {"parts", Json::array()}};
  for (int i = 0; i < 31; ++i) doc["connections"].push_back({{"out", "Neck"}, {"in", "Chest"}});
  writeJson(file, doc);
  REQUIRE(io::loadDocument(file).problems.empty());  // duplicates are checkDocument's to report
  doc["connections"].push_back({{"out", "Neck"}, {"in", "Chest"}});
  writeJson(file, doc);
  REQUIRE_ERROR(io::loadDocument(file).problems, "d.beast.json", "connections", "32 entries; expected at most 31");

  doc.erase("connections");
  for (int i = 0; i < 32; ++i) doc["parts"].push_back({{"slot", "Chest"}, {"animal", "x"}});
  writeJson(file, doc);
  REQUIRE_FALSE(io::hasErrors(io::loadDocument(file).problems));
  doc["parts"].push_back({{"slot", "Chest"}, {"animal", "x"}});
  writeJson(file, doc);
  REQUIRE_ERROR(io::loadDocument(file).problems, "d.beast.json", "parts", "33 entries; expected at most 32");
}

TEST_CASE("a document file is read up to 1 MiB and refused past it", "[io][limits]") {
  TempDir tmp;
  fs::path file = tmp.path / "d.beast.json";
  std::string text = R"({ "format": "beastmaster-creature", "version": 1, "parts": [] })";
  writeText(file, text + std::string(io::kMaxDocumentBytes - text.size(), ' '));
  REQUIRE(fs::file_size(file) == io::kMaxDocumentBytes);
  REQUIRE(io::loadDocument(file).problems.empty());
  writeText(file, text + std::string(io::kMaxDocumentBytes - text.size() + 1, ' '));
  REQUIRE_ERROR(io::loadDocument(file).problems, "d.beast.json", "", "expected at most 1048576");
}

// ---- Item 5: what the glTF format forbids --------------------------------------------------

TEST_CASE("a node child that does not exist, a cycle or the root as its own child is refused", "[io][gltf]") {
  TempDir tmp;
  SECTION("child 9999") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["nodes"][0]["children"].push_back(9999); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[0].children[6]", "node 9999 does not exist");
    REQUIRE(a.animal.part(Slot::Head) == nullptr);
  }
  SECTION("a cycle through the root") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["nodes"][1]["children"] = {0}; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[1].children", "only the root node 'Head' has any");
  }
  SECTION("a cycle between two children") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) {
      g.json["nodes"][2]["children"] = {3};
      g.json["nodes"][3]["children"] = {2};
    });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[2].children", "has children");
  }
  SECTION("the root listed as its own child") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["nodes"][0]["children"].push_back(0); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[0].children[6]", "lists itself");
  }
}

TEST_CASE("negative or misaligned byte offsets are refused", "[io][gltf]") {
  TempDir tmp;
  SECTION("negative accessor byteOffset") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["accessors"][0]["byteOffset"] = -4; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "accessors[0].byteOffset", "expected an integer from 0");
  }
  SECTION("accessor offset not a multiple of its component size") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["accessors"][0]["byteOffset"] = 1; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "accessors[0].byteOffset", "not aligned");
  }
  SECTION("buffer view shifted by one byte") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) {
      g.json["bufferViews"][1]["byteOffset"] = g.json["bufferViews"][1]["byteOffset"].get<int>() + 1;
      g.json["bufferViews"][1]["byteLength"] = g.json["bufferViews"][1]["byteLength"].get<int>() - 4;
      g.json["accessors"][1]["count"] = g.json["accessors"][1]["count"].get<int>() - 6;
    });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "accessors[1].byteOffset", "not aligned to its 4-byte components");
  }
  SECTION("a stride that is not a multiple of 4") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["bufferViews"][0]["byteStride"] = 13; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "bufferViews[0].byteStride", "a multiple of 4");
  }
}

TEST_CASE("POSITION min and max must be the data's bounds", "[io][gltf]") {
  TempDir tmp;
  SECTION("max contradicts the data") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["accessors"][0]["max"][1] = 5.0; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "accessors[0].max[1]", "the data's largest is");
  }
  SECTION("missing") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["accessors"][0].erase("min"); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "accessors[0].min", "must give its bounds");
  }
  SECTION("a view shifted by a whole float reads other numbers than its bounds say") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) {
      g.json["bufferViews"][0]["byteOffset"] = 4;
      g.json["bufferViews"][0]["byteLength"] = g.json["bufferViews"][0]["byteLength"].get<int>() - 4;
      g.json["accessors"][0]["count"] = g.json["accessors"][0]["count"].get<int>() - 1;
    });
    REQUIRE(a.animal.part(Slot::Head) == nullptr);
    REQUIRE(hasErrorIn(a.problems, "fixture_box/Head.glb"));
  }
}

TEST_CASE("a skin without extras.quads and a rotated locator are refused", "[io][gltf]") {
  TempDir tmp;
  SECTION("extras without quads") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["meshes"][0]["primitives"][0]["extras"] = Json::object(); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "meshes[0].primitives[0].extras.quads", "missing");
  }
  SECTION("locator with a rotation") {
    auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["nodes"][4]["rotation"] = {0, 0, 0.7071068, 0.7071068}; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[4]", "locators carry only a translation");
  }
}

TEST_CASE("asset version other than 2.x is refused", "[io][gltf]") {
  TempDir tmp;
  auto a = editGlb(tmp, "Head.glb", [](Glb& g) { g.json["asset"]["version"] = "1.0"; });
  REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "asset.version", "expected \"2.0\"");
  REQUIRE(a.animal.part(Slot::Head) == nullptr);
}

TEST_CASE("valid JSON followed by a NUL byte and garbage is refused", "[io][json]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  writeText(dir / "Tail.json", readText(dir / "Tail.json") + std::string("\0garbage", 8));
  writeText(dir / "animal.json", readText(dir / "animal.json") + std::string("\0", 1));
  auto a = io::loadAnimal(dir);
  REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "", "not valid JSON");
  REQUIRE_ERROR(a.problems, "fixture_box/animal.json", "", "not valid JSON");
  REQUIRE(a.animal.parts.empty());

  fs::path doc = tmp.path / "d.beast.json";
  writeText(doc, std::string(R"({ "format": "beastmaster-creature", "version": 1, "parts": [] })") + std::string("\0x", 2));
  REQUIRE_ERROR(io::loadDocument(doc).problems, "d.beast.json", "", "not valid JSON");

  Glb g = Glb::read(dir / "Head.glb");
  std::string withNul = g.json.dump() + std::string("\0junk", 5);
  g.json = Json::object();
  g.write(dir / "Head.glb");  // then put the chunk with the NUL in by hand
  std::string bytes = readText(dir / "Head.glb");
  std::string json = withNul;
  while (json.size() % 4) json += ' ';
  std::string out = bytes.substr(0, 12);
  auto put = [](std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xff);
  };
  put(out, static_cast<std::uint32_t>(json.size()));
  out += "JSON" + json + bytes.substr(20 + 4);  // the old chunk was "{}  "; the BIN chunk follows
  for (int i = 0; i < 4; ++i) out[8 + i] = char((out.size() >> (8 * i)) & 0xff);
  writeText(dir / "Head.glb", out);
  REQUIRE_ERROR(io::loadAnimal(dir).problems, "fixture_box/Head.glb", "", "NUL byte");
}

TEST_CASE("a part file that is a symbolic link out of the animal's folder is not read", "[io][library]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  fs::create_directory(tmp.path / "elsewhere");
  fs::rename(dir / "Tail.json", tmp.path / "elsewhere" / "Tail.json");
  fs::create_symlink(tmp.path / "elsewhere" / "Tail.json", dir / "Tail.json");
  fs::rename(dir / "Head.glb", dir / "head_real.glb");
  fs::create_symlink("head_real.glb", dir / "Head.glb");  // inside the folder: fine
  auto a = io::loadAnimal(dir);
  REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "", "outside the animal's folder");
  REQUIRE(a.animal.part(Slot::Tail) == nullptr);
  REQUIRE(a.animal.part(Slot::Head) != nullptr);
}

TEST_CASE("a FIFO in an animal folder or as a document is named as such, never read", "[io][library]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  fs::remove(dir / "Tail.json");
  REQUIRE(::mkfifo((dir / "Tail.json").c_str(), 0644) == 0);
  auto a = io::loadAnimal(dir);
  REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "", "not a regular file");
  REQUIRE(a.animal.part(Slot::Tail) == nullptr);
  fs::path doc = tmp.path / "d.beast.json";
  REQUIRE(::mkfifo(doc.c_str(), 0644) == 0);
  REQUIRE_ERROR(io::loadDocument(doc).problems, "d.beast.json", "", "not a regular file");
}

TEST_CASE("a library folder that does not exist is reported", "[io][library]") {
  TempDir tmp;
  io::LoadedLibrary lib = io::loadLibrary({tmp.path / "no_such"});
  REQUIRE_ERROR(lib.problems, "no_such", "", "library folder not found");
}
