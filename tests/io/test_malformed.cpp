// Malformed animal folders, each made from a copy of the fixture by editing one thing. Every
// case must give an error naming the file and the field, leave the broken part out, and never
// crash.
#include "io/library.h"
#include "io/part_gltf.h"
#include "io/part_sidecar.h"
#include "tests/data/fixture_box.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

namespace {

// Writes `part` into `dir` with the internal encoders, bypassing writeAnimal's validation.
void writeRawPart(const fs::path& dir, const PartAsset& part) {
  std::string glb, err;
  REQUIRE(io::encodePartGlb(part, glb, err));
  std::string name(slotName(part.slot));
  writeText(dir / (name + ".glb"), glb);
  writeText(dir / (name + ".json"), io::encodePartSidecar(part));
}

PartAsset fixturePart(Slot s) { return *testdata::makeFixtureBox().part(s); }

io::LoadedAnimal editAndLoad(const TempDir& tmp, const std::string& file, const std::function<void(Json&)>& edit) {
  fs::path dir = copyFixture(tmp);
  Json j = readJson(dir / file);
  edit(j);
  writeJson(dir / file, j);
  return io::loadAnimal(dir);
}

}  // namespace

TEST_CASE("missing field", "[io][malformed]") {
  TempDir tmp;
  SECTION("sidecar borders") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j.erase("borders"); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "borders", "missing");
    REQUIRE(a.animal.part(Slot::Head) == nullptr);
    REQUIRE(a.animal.part(Slot::Neck) != nullptr);
  }
  SECTION("bone binding") {
    auto a = editAndLoad(tmp, "Neck.json", [](Json& j) { j["bones"]["Cervical02"].erase("binding"); });
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "bones.Cervical02.binding", "missing");
  }
  SECTION("target type") {
    auto a = editAndLoad(tmp, "LtForearm.json", [](Json& j) { j["bones"]["LtRadius"]["targets"]["LtHumerus"].erase("type"); });
    REQUIRE_ERROR(a.problems, "fixture_box/LtForearm.json", "bones.LtRadius.targets.LtHumerus.type", "missing");
  }
  SECTION("animal name") {
    auto a = editAndLoad(tmp, "animal.json", [](Json& j) { j.erase("name"); });
    REQUIRE_ERROR(a.problems, "fixture_box/animal.json", "name", "missing");
    REQUIRE(a.animal.parts.empty());
  }
  SECTION("bone entry for a glTF bone node") {
    auto a = editAndLoad(tmp, "Chest.json", [](Json& j) { j["bones"].erase("Sternum"); });
    REQUIRE_ERROR(a.problems, "fixture_box/Chest.json", "bones.Sternum", "Chest/bone/Sternum");
  }
}

TEST_CASE("mistyped field", "[io][malformed]") {
  TempDir tmp;
  SECTION("binding is a string") {
    auto a = editAndLoad(tmp, "Neck.json", [](Json& j) { j["bones"]["Cervical01"]["binding"] = "0,0,1"; });
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "bones.Cervical01.binding", "expected an array");
    REQUIRE(a.animal.part(Slot::Neck) == nullptr);
  }
  SECTION("border index is a number with a fraction") {
    auto a = editAndLoad(tmp, "Tail.json", [](Json& j) { j["borders"]["Abdomen"][3] = 1.5; });
    REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "borders.Abdomen[3]", "expected an integer");
  }
  SECTION("stance is a number") {
    auto a = editAndLoad(tmp, "animal.json", [](Json& j) { j["stance"] = 3; });
    REQUIRE_ERROR(a.problems, "fixture_box/animal.json", "stance", "expected a string");
  }
  SECTION("connection type out of range") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["bones"]["Skull"]["targets"]["Cervical01"]["type"] = 12; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "bones.Skull.targets.Cervical01.type", "1..9");
  }
  SECTION("joint diameter is not positive") {
    auto a = editAndLoad(tmp, "LtThigh.json", [](Json& j) { j["bones"]["LtFemur"]["jointDiameters"]["distal"] = 0; });
    REQUIRE_ERROR(a.problems, "fixture_box/LtThigh.json", "bones.LtFemur.jointDiameters.distal", "> 0");
  }
  SECTION("not JSON at all") {
    fs::path dir = copyFixture(tmp);
    writeText(dir / "Head.json", "{ \"format\": \"beastmaster-part\", ");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "", "not valid JSON");
  }
}

TEST_CASE("wrong border count", "[io][malformed]") {
  TempDir tmp;
  auto a = editAndLoad(tmp, "Neck.json", [](Json& j) { j["borders"]["Head"].erase(j["borders"]["Head"].size() - 1); });
  REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "borders.Head", "a HeadNeck border has 24");
  REQUIRE(a.animal.part(Slot::Neck) == nullptr);
}

TEST_CASE("a border for a slot that is not a neighbour, and a missing one", "[io][malformed]") {
  TempDir tmp;
  auto a = editAndLoad(tmp, "Head.json", [](Json& j) {
    j["borders"]["Tail"] = j["borders"]["Neck"];
    j["borders"].erase("Neck");
  });
  REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "borders.Tail", "not a neighbour of Head");
  REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "borders.Neck", "missing");
}

TEST_CASE("out-of-range index", "[io][malformed]") {
  TempDir tmp;
  SECTION("border vertex") {
    auto a = editAndLoad(tmp, "Chest.json", [](Json& j) { j["borders"]["Neck"][0] = 99999; });
    REQUIRE_ERROR(a.problems, "fixture_box/Chest.json", "borders.Neck[0]", "out of range");
  }
  SECTION("joint vertex") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["bones"]["Skull"]["joints"][0]["vertices"][1] = 8; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "bones.Skull.joints[0].vertices[1]", "out of range");
  }
  SECTION("binding joint") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["bones"]["Mandible"]["binding"][7] = 2; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "bones.Mandible.binding[7]", "out of range");
  }
  SECTION("binding length") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["bones"]["Mandible"]["binding"].erase(0); });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "bones.Mandible.binding", "one per bone mesh vertex (8)");
  }
  SECTION("skin index in the glb") {
    fs::path dir = copyFixture(tmp);
    PartAsset p = fixturePart(Slot::Tail);
    p.skin.quads[2][1] = 5000;
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Tail.glb", "Tail/skin.quads[2]", "out of range");
  }
}

TEST_CASE("a border that is not a loop on the open boundary", "[io][malformed]") {
  TempDir tmp;
  auto a = editAndLoad(tmp, "Tail.json", [](Json& j) { std::swap(j["borders"]["Abdomen"][2], j["borders"]["Abdomen"][5]); });
  REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "borders.Abdomen[1]", "not joined by a skin edge");
}

TEST_CASE("truncated .glb", "[io][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  std::string bytes = readText(dir / "Chest.glb");
  SECTION("cut in half") {
    writeText(dir / "Chest.glb", bytes.substr(0, bytes.size() / 2));
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Chest.glb", "header.length", "truncated");
    REQUIRE(a.animal.part(Slot::Chest) == nullptr);
  }
  SECTION("cut anywhere: always an error, never a crash") {
    for (size_t n : {size_t(0), size_t(3), size_t(12), size_t(19), size_t(20), size_t(64), bytes.size() - 1}) {
      writeText(dir / "Chest.glb", bytes.substr(0, n));
      auto a = io::loadAnimal(dir);
      INFO("cut at " << n << "\n" << dump(a.problems));
      REQUIRE(a.animal.part(Slot::Chest) == nullptr);
      REQUIRE(hasErrorIn(a.problems, "fixture_box/Chest.glb"));
    }
  }
  SECTION("header length patched to match but chunks cut short") {
    std::string cut = bytes.substr(0, bytes.size() - 100);
    std::uint32_t len = static_cast<std::uint32_t>(cut.size());
    for (int i = 0; i < 4; ++i) cut[8 + i] = char((len >> (8 * i)) & 0xff);
    writeText(dir / "Chest.glb", cut);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Chest.glb", "chunks[1].length", "truncated");
  }
}

TEST_CASE("unknown format or version", "[io][malformed]") {
  TempDir tmp;
  SECTION("newer part version") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["version"] = 3; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "version", "newer than this build understands");
  }
  SECTION("a version 1 part, with the border counts before issue 12") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["version"] = 1; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "version", "version 1 has the old border vertex counts");
    REQUIRE(a.animal.part(Slot::Head) == nullptr);
  }
  SECTION("unknown part format") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) { j["format"] = "beastmaster-creature"; });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "format", "unknown format 'beastmaster-creature'");
  }
  SECTION("newer animal version") {
    auto a = editAndLoad(tmp, "animal.json", [](Json& j) { j["version"] = 7; });
    REQUIRE_ERROR(a.problems, "fixture_box/animal.json", "version", "newer");
    REQUIRE(a.animal.parts.empty());
  }
  SECTION("version is a string") {
    auto a = editAndLoad(tmp, "animal.json", [](Json& j) { j["version"] = "1"; });
    REQUIRE_ERROR(a.problems, "fixture_box/animal.json", "version", "expected an integer");
  }
}

TEST_CASE("absurd counts", "[io][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  Glb g = Glb::read(dir / "Abdomen.glb");
  SECTION("accessor count") {
    g.json["accessors"][0]["count"] = 100000000;
    g.write(dir / "Abdomen.glb");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Abdomen.glb", "accessors[0].count", "absurd");
  }
  SECTION("accessor count beyond its buffer view") {
    g.json["accessors"][0]["count"] = 5000;
    g.write(dir / "Abdomen.glb");
    auto a = io::loadAnimal(dir);
    INFO(dump(a.problems));
    REQUIRE(a.animal.part(Slot::Abdomen) == nullptr);
    REQUIRE(hasError(a.problems, "fixture_box/Abdomen.glb", "accessors[0].count", "bytes"));
  }
  SECTION("buffer byteLength") {
    g.json["buffers"][0]["byteLength"] = 1ull << 40;
    g.write(dir / "Abdomen.glb");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Abdomen.glb", "buffers[0].byteLength", "at most 64 MiB");
  }
  SECTION("joint count") {
    Json j = readJson(dir / "Neck.json");
    Json joints = Json::array();
    for (int i = 0; i < 300; ++i) joints.push_back(Json{{"name", "j" + std::to_string(i)}, {"vertices", {0}}});
    j["bones"]["Cervical01"]["joints"] = joints;
    writeJson(dir / "Neck.json", j);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "bones.Cervical01.joints", "at most 255");
  }
}

TEST_CASE("misnamed bone", "[io][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  SECTION("not canonical") {
    PartAsset p = fixturePart(Slot::Neck);
    p.bones[1].name = "Cervical2";
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "bones.Cervical2", "expected 'Cervical02'");
    REQUIRE(a.animal.part(Slot::Neck) == nullptr);
  }
  SECTION("wrong slot for the bone") {
    PartAsset p = fixturePart(Slot::LtThigh);
    p.bones[0].name = "LtHumerus";
    p.connections.clear();
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/LtThigh.json", "bones.LtHumerus", "does not belong in a Thigh part");
  }
  SECTION("wrong side") {
    PartAsset p = fixturePart(Slot::LtForearm);
    p.bones[1].name = "RtUlna";
    p.connections[0].entries.pop_back();
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/LtForearm.json", "bones.RtUlna", "wrong side");
  }
}

TEST_CASE("mirror mismatch", "[io][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  SECTION("a moved vertex") {
    PartAsset p = fixturePart(Slot::RtPes);
    p.skin.positions[4].x += 0.001f;
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/RtPes.glb", "RtPes/skin.POSITION[4]", "mirror of LtPes");
    REQUIRE(a.animal.part(Slot::RtPes) == nullptr);
    REQUIRE(a.animal.part(Slot::LtPes) != nullptr);
  }
  SECTION("quads not mirrored") {
    PartAsset p = fixturePart(Slot::RtManus);
    auto& q = p.skin.quads[0];
    q = {q[1], q[2], q[3], q[0]};  // same face, other first vertex: not what mesh.h `mirrored` gives
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/RtManus.glb", "RtManus/skin.quads[0]", "the mirror of LtManus");
  }
  SECTION("a bone name without its counterpart") {
    PartAsset p = fixturePart(Slot::RtLowerLeg);
    p.bones.pop_back();  // RtFibula
    p.connections[0].entries.pop_back();
    writeRawPart(dir, p);
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/RtLowerLeg.json", "bones.RtFibula", "missing; LtLowerLeg has 'LtFibula'");
  }
}

TEST_CASE("unresolvable connection entries", "[io][malformed]") {
  TempDir tmp;
  SECTION("in bone missing from the in part") {
    auto a = editAndLoad(tmp, "Head.json", [](Json& j) {
      j["connections"]["Neck"][0]["in"] = "Cervical09";
      j["bones"]["Skull"]["targets"]["Cervical09"] = {{"type", 4}};
    });
    REQUIRE_ERROR(a.problems, "fixture_box/Head.json", "connections.Neck[0].in", "not a bone of this animal's Neck part");
  }
  SECTION("out series that matches nothing") {
    auto a = editAndLoad(tmp, "Neck.json", [](Json& j) { j["connections"]["Head"][0]["out"] = "Thoracic*"; });
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "connections.Head[0].out", "matches no bone of this part");
  }
  SECTION("out bone without a targets entry") {
    auto a = editAndLoad(tmp, "Tail.json", [](Json& j) { j["bones"]["Caudal01"]["targets"].erase("Lumbar02"); });
    REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "bones.Caudal01.targets", "no entry for 'Lumbar02'");
  }
  SECTION("list keyed by a slot that is not a neighbour") {
    auto a = editAndLoad(tmp, "Tail.json", [](Json& j) { j["connections"]["Head"] = Json::array(); });
    REQUIRE_ERROR(a.problems, "fixture_box/Tail.json", "connections.Head", "not a neighbour of Tail");
  }
  SECTION("template that is not a vertebra of the part") {
    auto a = editAndLoad(tmp, "Neck.json", [](Json& j) { j["bones"]["Cervical03"]["targets"]["Thoracic01"]["template"] = "Thoracic02"; });
    REQUIRE_ERROR(a.problems, "fixture_box/Neck.json", "bones.Cervical03.targets.Thoracic01.template", "not a bone of this part");
  }
}

TEST_CASE("glTF structure problems", "[io][malformed]") {
  TempDir tmp;
  fs::path dir = copyFixture(tmp);
  Glb g = Glb::read(dir / "Head.glb");
  SECTION("no root node for the slot") {
    g.json["nodes"][0]["name"] = "Skull";
    g.write(dir / "Head.glb");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes", "no root node named 'Head'");
  }
  SECTION("skin without extras.quads") {
    g.json["meshes"][0]["primitives"][0].erase("extras");
    g.write(dir / "Head.glb");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "meshes[0].primitives[0].extras.quads", "quads");
  }
  SECTION("a transformed bone node") {
    g.json["nodes"][2]["translation"] = {0.0, 1.0, 0.0};
    g.write(dir / "Head.glb");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "nodes[2]", "identity");
  }
  SECTION("not glTF") {
    writeText(dir / "Head.glb", "hello, this is not a binary glTF file at all");
    auto a = io::loadAnimal(dir);
    REQUIRE_ERROR(a.problems, "fixture_box/Head.glb", "", "magic");
  }
}
