// Writes the test animals of tests/data:
//   make_fixture OUT_DIR                e.g. make_fixture tests/data/animals/fixture_box
//   make_fixture --malformed OUT_DIR    e.g. make_fixture --malformed tests/data/malformed
// Test-only tool; the committed copies under tests/data are its output (tests/data/README.md).
//
// The malformed folders are each a one-part animal (the fixture's Tail, id = the case name) with
// one fault, written with the raw encoders because writeAnimal refuses to write a broken animal.
// `beastmaster validate` must report each one invalid, naming the file and the field
// (tests/CMakeLists.txt, the cli_validate_malformed_* tests).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/animal_file.h"
#include "io/library.h"
#include "io/part_gltf.h"
#include "io/part_sidecar.h"
#include "tests/data/fixture_box.h"

namespace fs = std::filesystem;
using namespace bm;

namespace {

bool writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
  return out.good();
}

// The Tail part alone as animal `id`: the same geometry and bones, no neighbours present.
struct OnePart {
  AnimalInfo info;
  PartAsset tail;
};

OnePart tailAnimal(const std::string& id) {
  Animal fixture = testdata::makeFixtureBox();
  OnePart a{fixture.info, *fixture.part(Slot::Tail)};
  a.info.id = id;
  a.info.name = "Malformed " + id;
  a.tail.animal = id;
  return a;
}

// Writes animal.json, Tail.glb and Tail.json as they are, without validation. The edit hooks
// change the encoded bytes of one file.
struct Encoded {
  std::string animalJson, glb, sidecar;
};

bool encode(const OnePart& a, Encoded& e) {
  std::string error;
  if (!io::encodeAnimalFile(a.info, R"({"origin": "tests/data/make_fixture.cpp --malformed"})", e.animalJson, error) ||
      !io::encodePartGlb(a.tail, e.glb, error)) {
    std::fprintf(stderr, "make_fixture: %s: %s\n", a.info.id.c_str(), error.c_str());
    return false;
  }
  e.sidecar = io::encodePartSidecar(a.tail);
  return true;
}

// A .glb's JSON and BIN chunks.
bool splitGlb(const std::string& glb, nlohmann::ordered_json& json, std::string& bin) {
  auto u32 = [&](size_t at) {
    return std::uint32_t(std::uint8_t(glb[at])) | std::uint32_t(std::uint8_t(glb[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(glb[at + 2])) << 16 | std::uint32_t(std::uint8_t(glb[at + 3])) << 24;
  };
  if (glb.size() < 20) return false;
  size_t jsonLen = u32(12), binAt = 20 + jsonLen;
  if (binAt + 8 > glb.size()) return false;
  json = nlohmann::ordered_json::parse(glb.substr(20, jsonLen));
  bin = glb.substr(binAt + 8, u32(binAt));
  return true;
}

struct Case {
  const char* id;
  std::function<void(OnePart&)> editAsset;       // before encoding
  std::function<bool(const fs::path&, Encoded&)> editFiles;  // after encoding; may write extra files
};

bool writeCase(const fs::path& root, const Case& c) {
  fs::path dir = root / c.id;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "make_fixture: %s: %s\n", dir.string().c_str(), ec.message().c_str());
    return false;
  }
  OnePart a = tailAnimal(c.id);
  if (c.editAsset) c.editAsset(a);
  Encoded e;
  if (!encode(a, e)) return false;
  if (c.editFiles && !c.editFiles(dir, e)) return false;
  bool ok = writeBytes(dir / "animal.json", e.animalJson) && writeBytes(dir / "Tail.json", e.sidecar);
  if (!e.glb.empty()) ok = ok && writeBytes(dir / "Tail.glb", e.glb);
  if (!ok) std::fprintf(stderr, "make_fixture: could not write %s\n", dir.string().c_str());
  return ok;
}

const Case kCases[] = {
    // Tail's border towards the Abdomen must have 8 vertices (AbdomenTail); give it 7.
    {"wrong_border_count", [](OnePart& a) { a.tail.borders[0].loop.pop_back(); }, nullptr},
    // A border index past the skin's vertices.
    {"bad_index", [](OnePart& a) { a.tail.borders[0].loop[2] = 9999; }, nullptr},
    // The .glb cut in half: its header length no longer fits the file.
    {"truncated_glb", nullptr,
     [](const fs::path&, Encoded& e) {
       e.glb.resize(e.glb.size() / 2);
       return true;
     }},
    // A .gltf whose buffer lives one folder up (the file is there, so only the URI check stops it).
    {"buffer_uri_outside", nullptr,
     [](const fs::path& dir, Encoded& e) {
       nlohmann::ordered_json j;
       std::string bin;
       if (!splitGlb(e.glb, j, bin)) return false;
       j["buffers"][0]["uri"] = "../buffer_uri_outside.bin";
       e.glb.clear();
       return writeBytes(dir.parent_path() / "buffer_uri_outside.bin", bin) && writeBytes(dir / "Tail.gltf", j.dump(1));
     }},
    // animal.json from a newer beastmaster.
    {"unknown_version", nullptr,
     [](const fs::path&, Encoded& e) {
       nlohmann::ordered_json j = nlohmann::ordered_json::parse(e.animalJson);
       j["version"] = 2;
       e.animalJson = j.dump(2) + "\n";
       return true;
     }},
    // A vertebra named "Caudal1" everywhere it appears: the convention wants "Caudal01".
    {"misnamed_bone",
     [](OnePart& a) {
       auto rename = [](std::string& s) {
         if (s == "Caudal01") s = "Caudal1";
         else if (s.rfind("Caudal01/", 0) == 0) s = "Caudal1" + s.substr(8);
       };
       for (Bone& b : a.tail.bones) {
         rename(b.name);
         for (BoneTarget& t : b.targets) rename(t.templateBone);
       }
       for (Locator& l : a.tail.locators) rename(l.name);
       for (ConnectionList& cl : a.tail.connections)
         for (BoneConnection& e : cl.entries) rename(e.out);
     },
     nullptr},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--malformed") {
    for (const Case& c : kCases)
      if (!writeCase(argv[2], c)) return 1;
    return 0;
  }
  if (argc != 2 || argv[1][0] == '-') {
    std::fputs("usage: make_fixture OUT_DIR | make_fixture --malformed OUT_DIR\n", stderr);
    return 2;
  }
  io::WriteResult r = io::writeAnimal(testdata::makeFixtureBox(), argv[1],
                                      R"({"origin": "tests/data/make_fixture.cpp"})");
  if (!r) {
    std::fprintf(stderr, "make_fixture: %s\n", r.error.c_str());
    return 1;
  }
  return 0;
}
