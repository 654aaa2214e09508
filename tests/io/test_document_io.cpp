// Creature documents: save/load round trip, field types, versions, and the library check.
#include <fstream>
#include <unistd.h>

#include "engine/document.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

namespace {
Document sampleDocument() {
  Document d;
  PartPlacement chest;
  chest.slot = Slot::Chest;
  chest.animal = "fixture_box";
  PartPlacement neck;
  neck.slot = Slot::Neck;
  neck.animal = "fixture_box";
  neck.snap = true;
  neck.align = SnapAlign::Posture;
  neck.translate = {0, 0.2f, 0.3f};
  neck.rotateDegrees = {-20, 0, 0};
  neck.scale = 1.25f;
  d.parts = {chest, neck};
  d.connections = {{Slot::Neck, Slot::Chest}};
  return d;
}
}  // namespace

TEST_CASE("a saved document loads back equal, library folders relative to it", "[io][document]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  Document d = sampleDocument();
  REQUIRE(io::saveDocument(file, d, {tmp.path / "animals"}).ok);
  Json j = readJson(file);
  REQUIRE(j["library"][0] == "animals");
  REQUIRE(j["parts"][1]["translate"][1] == 0.2);
  REQUIRE(j["parts"][1]["align"] == "posture");
  REQUIRE_FALSE(j["parts"][0].contains("align"));  // the default, socket, is not written
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  REQUIRE(back.document == d);
  REQUIRE(back.libraryDirs == std::vector<fs::path>{tmp.path / "animals"});
}

TEST_CASE("document fields of the wrong type name the field", "[io][document]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  REQUIRE(io::saveDocument(file, sampleDocument()).ok);
  Json j = readJson(file);
  SECTION("translate") { j["parts"][1]["translate"] = {1, 2}; }
  SECTION("slot") { j["parts"][0]["slot"] = "Wing"; }
  SECTION("scale") { j["parts"][1]["scale"] = -1; }
  SECTION("snap") { j["parts"][1]["snap"] = "yes"; }
  SECTION("align") { j["parts"][1]["align"] = "gravity"; }
  SECTION("align type") { j["parts"][1]["align"] = true; }
  SECTION("connection in") { j["connections"][0].erase("in"); }
  SECTION("version") { j["version"] = 4; }
  SECTION("format") { j["format"] = "beastmaster-animal"; }
  writeJson(file, j);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(io::hasErrors(back.problems));
  REQUIRE(back.document.parts.empty());
  const io::Problem& p = back.problems.front();
  REQUIRE(p.file == file.string());
  REQUIRE_FALSE(p.field.empty());
  REQUIRE((p.field.rfind("parts[", 0) == 0 || p.field.rfind("connections[0]", 0) == 0 || p.field == "version" ||
           p.field == "format"));
}

TEST_CASE("a document is checked against the fixture library", "[io][document]") {
  io::LoadedLibrary lib = io::loadLibrary({fs::path(BM_TEST_DATA) / "animals"});
  Document d = sampleDocument();
  REQUIRE(checkDocument(lib.library, d).empty());
  d.parts[1].animal = "unicorn";
  d.connections.push_back({Slot::Head, Slot::Chest});
  auto problems = checkDocument(lib.library, d);
  REQUIRE(problems.size() >= 2);
  REQUIRE(problems[0].field == "parts[1].animal");
}

TEST_CASE("unlinked connections are saved and read back", "[io][document]") {
  fs::path dir = fs::temp_directory_path() / ("bm_unlinked_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Document d;
  d.parts = {{Slot::Chest, "fixture_box"}, {Slot::Neck, "fixture_box"}, {Slot::Head, "fixture_box"}};
  d.connections = {{Slot::Neck, Slot::Chest}, {Slot::Neck, Slot::Head}};
  d.connections[1].unlinked = true;
  // The hold's matrices round-trip bit for bit (an inexact one would move the part on reopening).
  glm::mat4 out(1.0f), in(1.0f);
  out[3] = glm::vec4(0.1f, 1.0f / 3.0f, -2e-7f, 1.0f);
  in[0][1] = 0.70710677f;
  d.connections[1].hold = UnlinkHold{out, in};
  REQUIRE(io::saveDocument(dir / "u.beast.json", d));
  io::LoadedDocument back = io::loadDocument(dir / "u.beast.json");
  REQUIRE(back.problems.empty());
  CHECK(back.document == d);
  CHECK(back.document.connections[1].unlinked);
  CHECK_FALSE(back.document.connections[0].unlinked);
  {
    std::ofstream f(dir / "badhold.beast.json");
    f << R"({"format":"beastmaster-creature","version":1,"parts":[{"slot":"Chest","animal":"a"},{"slot":"Neck","animal":"a"}],"connections":[{"out":"Neck","in":"Chest","unlinked":true,"hold":{"out":[1,2],"in":[]}}]})";
  }
  io::LoadedDocument badHold = io::loadDocument(dir / "badhold.beast.json");
  REQUIRE_FALSE(badHold.problems.empty());
  CHECK(badHold.problems[0].field == "connections[0].hold.out");
  // A mistyped flag names the field.
  {
    std::ofstream f(dir / "bad.beast.json");
    f << R"({"format":"beastmaster-creature","version":1,"parts":[{"slot":"Chest","animal":"a"},{"slot":"Neck","animal":"a"}],"connections":[{"out":"Neck","in":"Chest","unlinked":"yes"}]})";
  }
  io::LoadedDocument bad = io::loadDocument(dir / "bad.beast.json");
  REQUIRE_FALSE(bad.problems.empty());
  CHECK(bad.problems[0].field == "connections[0].unlinked");
  fs::remove_all(dir);
}

namespace {
// A document with the extra limb pair (docs/formats.md, "Extra limb pairs").
Document extraPairDocument() {
  Document d;
  d.parts = {{Slot::Chest, "fixture_box"}, {Slot::LtUpperArm, "fixture_box"}};
  for (Slot s : {Slot::LtUpperArm2, Slot::RtUpperArm2, Slot::LtForearm2}) {
    PartPlacement p;
    p.slot = s;
    p.animal = "fixture_box";
    p.snap = true;
    p.align = SnapAlign::Posture;
    p.scale = 1.5f;
    if (slotRegion(s) == Region::UpperArm) p.attach = LimbAttachment{Slot::Chest, AttachSite::Back};
    d.parts.push_back(p);
  }
  d.connections = {{Slot::LtUpperArm, Slot::Chest}, {Slot::LtUpperArm2, Slot::Chest}, {Slot::LtForearm2, Slot::LtUpperArm2}};
  return d;
}
}  // namespace

TEST_CASE("a document with an extra limb pair is written as version 2 and reads back equal", "[io][document][extra]") {
  TempDir tmp;
  const fs::path file = tmp.path / "w.beast.json";
  const Document d = extraPairDocument();
  REQUIRE(io::saveDocument(file, d).ok);
  const Json j = readJson(file);
  CHECK(j["version"] == 2);
  CHECK(j["parts"][2]["slot"] == "LtUpperArm#2");
  CHECK(j["parts"][2]["attach"] == Json{{"to", "Chest"}, {"site", "back"}});
  CHECK_FALSE(j["parts"][4].contains("attach"));
  CHECK(j["connections"][2] == Json{{"out", "LtForearm#2"}, {"in", "LtUpperArm#2"}});
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  CHECK(back.document == d);
  // Without the extra parts it is a version 1 document again, byte for byte what version 1 wrote.
  Document plain = d;
  plain.parts.resize(2);
  plain.connections.resize(1);
  REQUIRE(io::saveDocument(file, plain).ok);
  CHECK(readJson(file)["version"] == 1);
}

TEST_CASE("a document with a second trunk (the centaur example) reads, writes and reads back equal as version 2",
          "[io][document][trunk]") {
  TempDir tmp;
  io::LoadedDocument ex = io::loadDocument(fs::path(BM_TEST_DATA) / "../../assets/examples/centaur.beast.json");
  INFO(dump(ex.problems));
  REQUIRE(ex.problems.empty());
  const Document& d = ex.document;
  REQUIRE(d.find(Slot::Chest2));
  CHECK(d.find(Slot::Chest2)->attach == LimbAttachment{Slot::Chest, AttachSite::Front});
  for (Slot s : {Slot::Neck2, Slot::Head2, Slot::LtUpperArm3, Slot::RtManus3}) CHECK(d.find(s));
  CHECK_FALSE(d.find(Slot::Neck));
  const fs::path file = tmp.path / "c.beast.json";
  REQUIRE(io::saveDocument(file, d).ok);
  const Json j = readJson(file);
  CHECK(j["version"] == 2);
  bool front = false;
  for (const Json& p : j["parts"])
    if (p["slot"] == "Chest#2") front = p["attach"] == Json{{"to", "Chest"}, {"site", "front"}};
  CHECK(front);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  CHECK(back.document == d);
  // A second trunk's slot in a version 1 document is refused, naming the field.
  Json old = j;
  old["version"] = 1;
  for (Json& p : old["parts"]) p.erase("attach");
  writeJson(file, old);
  io::LoadedDocument refused = io::loadDocument(file);
  REQUIRE_FALSE(refused.problems.empty());
  CHECK(refused.problems.front().field.rfind("parts[", 0) == 0);
}

TEST_CASE("extra limb fields are refused where they do not belong, naming the field", "[io][document][extra]") {
  TempDir tmp;
  const fs::path file = tmp.path / "w.beast.json";
  REQUIRE(io::saveDocument(file, extraPairDocument()).ok);
  Json j = readJson(file);
  std::string field;
  SECTION("an extra slot in a version 1 document") {
    j["version"] = 1;
    j["parts"][2].erase("attach");
    j["parts"][3].erase("attach");
    field = "parts[2].slot";
  }
  SECTION("attach in a version 1 document") {
    j["version"] = 1;
    j["parts"][2]["slot"] = "LtUpperArm";
    field = "parts[2].attach";
  }
  SECTION("an unknown site") {
    j["parts"][2]["attach"]["site"] = "belly";
    field = "parts[2].attach.site";
  }
  SECTION("attach without a site") {
    j["parts"][2]["attach"].erase("site");
    field = "parts[2].attach.site";
  }
  SECTION("an instance that does not exist") {
    j["parts"][2]["slot"] = "LtUpperArm#4";
    field = "parts[2].slot";
  }
  SECTION("a version newer than this build") {
    j["version"] = 4;
    field = "version";
  }
  writeJson(file, j);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(io::hasErrors(back.problems));
  CHECK(back.document.parts.empty());
  CHECK(back.problems.front().field == field);
}

TEST_CASE("checkDocument holds an extra limb to its attachment and direction", "[io][document][extra]") {
  io::LoadedLibrary lib = io::loadLibrary({fs::path(BM_TEST_DATA) / "animals"});
  Document d = extraPairDocument();
  INFO(checkDocument(lib.library, d).size());
  REQUIRE(checkDocument(lib.library, d).empty());
  SECTION("an extra upper arm without attach") {
    d.parts[2].attach.reset();
    REQUIRE_FALSE(checkDocument(lib.library, d).empty());
    CHECK(checkDocument(lib.library, d)[0].field == "parts[2].attach");
  }
  SECTION("attach on a primary part") {
    d.parts[1].attach = LimbAttachment{};
    CHECK(checkDocument(lib.library, d)[0].field == "parts[1].attach");
  }
  SECTION("the chest connecting to an extra arm") {
    d.connections[1] = {Slot::Chest, Slot::LtUpperArm2};
    CHECK(checkDocument(lib.library, d)[0].field == "connections[1]");
  }
  SECTION("an extra forearm on a primary upper arm") {
    d.connections[2] = {Slot::LtForearm2, Slot::LtUpperArm};
    CHECK(checkDocument(lib.library, d)[0].field == "connections[2]");
  }
}

TEST_CASE("a document's pose is saved as XYZ Euler degrees per joint and reads back equal", "[io][document][pose]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  Document d = sampleDocument();
  // A document without a pose writes none, and a file without one loads with the rest pose.
  REQUIRE(io::saveDocument(file, d).ok);
  CHECK_FALSE(readJson(file).contains("pose"));
  CHECK(io::loadDocument(file).document.pose.empty());
  d.pose = {{"LtThigh_Femur", {30, 0, -5.5f}}, {"Neck_Cervical03", {-12.25f, 4, 0}}};
  REQUIRE(io::saveDocument(file, d).ok);
  Json j = readJson(file);
  // Version 3, so that a build without poses refuses the file rather than open it at rest and
  // save the pose away.
  CHECK(j["version"] == 3);
  CHECK(j["pose"]["LtThigh_Femur"][0] == 30);
  CHECK(j["pose"]["LtThigh_Femur"][2] == -5.5);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  CHECK(back.document == d);
  CHECK(back.document.pose == d.pose);
  // A pose in a version 1 file (the first build with poses wrote those) still reads.
  j["version"] = 1;
  writeJson(file, j);
  io::LoadedDocument v1 = io::loadDocument(file);
  REQUIRE(v1.problems.empty());
  CHECK(v1.document.pose == d.pose);
}

TEST_CASE("a bad pose entry is refused naming the joint", "[io][document][pose]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  REQUIRE(io::saveDocument(file, sampleDocument()).ok);
  Json j = readJson(file);
  std::string field;
  SECTION("not an object") { j["pose"] = Json::array(); field = "pose"; }
  SECTION("name") { j["pose"]["Lt Thigh/Femur"] = {1, 2, 3}; field = "pose.Lt Thigh/Femur"; }
  SECTION("angles") { j["pose"]["LtThigh_Femur"] = {1, 2}; field = "pose.LtThigh_Femur"; }
  SECTION("range") { j["pose"]["LtThigh_Femur"] = {1, 2, 1e9}; field = "pose.LtThigh_Femur[2]"; }
  writeJson(file, j);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(io::hasErrors(back.problems));
  CHECK(back.problems.front().field == field);
  CHECK(back.document.parts.empty());
}

TEST_CASE("length and thickness are written only when not 1 and read back equal", "[io][document][proportions]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  Document d = sampleDocument();
  REQUIRE(io::saveDocument(file, d).ok);
  const std::string plain = [&] {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  REQUIRE(plain.find("length") == std::string::npos);
  REQUIRE(plain.find("thickness") == std::string::npos);
  d.parts[1].length = 1.5f;
  d.parts[0].thickness = 0.8f;
  REQUIRE(io::saveDocument(file, d).ok);
  Json j = readJson(file);
  REQUIRE(j["parts"][1]["length"] == 1.5);
  REQUIRE_FALSE(j["parts"][1].contains("thickness"));
  REQUIRE(j["parts"][0]["thickness"].get<float>() == 0.8f);
  REQUIRE(j["version"] == 1);  // an optional field: old readers of version 1 never see it unless used
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(back.problems.empty());
  REQUIRE(back.document == d);
}

TEST_CASE("a length or thickness out of range or of the wrong type is refused, naming the field",
          "[io][document][proportions]") {
  TempDir tmp;
  fs::path file = tmp.path / "c.beast.json";
  REQUIRE(io::saveDocument(file, sampleDocument()).ok);
  Json j = readJson(file);
  std::string field = "parts[1].length";
  SECTION("too long") { j["parts"][1]["length"] = 5; }
  SECTION("zero") { j["parts"][1]["length"] = 0; }
  SECTION("a string") { j["parts"][1]["length"] = "long"; }
  SECTION("thickness") {
    j["parts"][1]["thickness"] = 0.1;
    field = "parts[1].thickness";
  }
  writeJson(file, j);
  io::LoadedDocument back = io::loadDocument(file);
  INFO(dump(back.problems));
  REQUIRE(io::hasErrors(back.problems));
  REQUIRE(back.document.parts.empty());
  REQUIRE(back.problems.front().field == field);
  REQUIRE(back.problems.front().file == file.string());
}

TEST_CASE("checkDocument refuses proportions out of range and on the head", "[io][document][proportions]") {
  io::LoadedLibrary lib = io::loadLibrary({fs::path(BM_TEST_DATA) / "animals"});
  Document d = sampleDocument();
  d.parts[1].length = 9.0f;
  auto problems = checkDocument(lib.library, d);
  REQUIRE(problems.size() == 1);
  REQUIRE(problems[0].field == "parts[1].length");
  d.parts[1].length = 2.0f;
  REQUIRE(checkDocument(lib.library, d).empty());
  PartPlacement head;
  head.slot = Slot::Head;
  head.animal = "fixture_box";
  head.thickness = 1.2f;
  d.parts.push_back(head);
  problems = checkDocument(lib.library, d);
  REQUIRE_FALSE(problems.empty());
  REQUIRE(problems[0].field == "parts[2].thickness");
  REQUIRE(problems[0].message.find("skull") != std::string::npos);
}
