// libFuzzer target: the part glTF reader (io/part_gltf.h). Input starting with the binary magic
// "glTF" is read as <Slot>.glb, anything else as <Slot>.gltf, in an animal folder of its own
// (so external URIs resolve against an empty folder). Geometry that reads is joined with the
// fixture animal's sidecar of the same slot, as the library loader joins them, and validated
// (engine/validate.h). A part that validates must encode, read back and encode to the same bytes.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/validate.h"
#include "io/part_gltf.h"
#include "tests/fuzz/fixture_animal.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  static const std::filesystem::path animalDir = [] {
    std::filesystem::path d = fuzz::scratchDir() / "animal";
    std::filesystem::create_directories(d);
    return d;
  }();
  const Slot slot = fuzz::slotOfInput({reinterpret_cast<const char*>(data), size});
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const auto file = fuzz::writeInput(animalDir, std::string(slotName(slot)) + (binary ? ".glb" : ".gltf"), data, size);
  io::PartGeometry geo;
  io::Problems problems;
  const bool ok = io::readPartGeometry(file, animalDir, slot, geo, problems);
  std::filesystem::remove(file);
  if (!ok) return 0;

  PartAsset part;
  part.animal = "fixture_box";
  part.slot = slot;
  part.skin = std::move(geo.skin);
  part.locators = std::move(geo.locators);
  const PartAsset* side = fuzz::fixtureAnimal().part(slot);
  if (side) {
    part.borders = side->borders;
    part.connections = side->connections;
  }
  for (Bone& b : geo.bones) {
    if (side)
      if (const Bone* s = side->findBone(b.name)) {
        b.joints = s->joints;
        b.binding = s->binding;
        b.jointDiameters = s->jointDiameters;
        b.targets = s->targets;
      }
    part.bones.push_back(std::move(b));
  }
  if (!validatePart(part).empty()) return 0;

  std::string bytes, error;
  if (!io::encodePartGlb(part, bytes, error)) return 0;  // too large to write is refused, not a finding
  const auto again = fuzz::writeInput(animalDir, std::string(slotName(slot)) + ".glb",
                                      reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  io::PartGeometry back;
  io::Problems backProblems;
  const bool backOk = io::readPartGeometry(again, animalDir, slot, back, backProblems);
  std::filesystem::remove(again);
  std::string bytesAgain;
  if (backOk) {
    part.skin = std::move(back.skin);
    part.locators = std::move(back.locators);
    for (size_t i = 0; i < part.bones.size() && i < back.bones.size(); ++i) part.bones[i].mesh = back.bones[i].mesh;
  }
  if (!backOk || back.bones.size() != part.bones.size() || !io::encodePartGlb(part, bytesAgain, error) ||
      bytesAgain != bytes) {
    std::fprintf(stderr, "bm fuzz: a valid part does not read back to the same glb: %s\n",
                 backProblems.empty() ? "different bytes" : backProblems.front().str().c_str());
    std::abort();
  }
  return 0;
}
