// libFuzzer target: the part sidecar reader (io/part_sidecar.h), then the engine's structural
// validation (engine/validate.h) of the sidecar joined with the fixture animal's meshes of the
// same slot, as the library loader joins them. A sidecar that validates must encode, read back
// and encode again to the same text.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "engine/validate.h"
#include "io/part_sidecar.h"
#include "tests/fuzz/fixture_animal.h"

namespace {

bm::PartAsset joinWithFixture(bm::Slot slot, bm::io::PartSidecar side) {
  bm::PartAsset part;
  part.animal = "fixture_box";
  part.slot = slot;
  part.borders = std::move(side.borders);
  part.connections = std::move(side.connections);
  const bm::PartAsset* geo = bm::fuzz::fixtureAnimal().part(slot);
  if (geo) {
    part.skin = geo->skin;
    part.locators = geo->locators;
  }
  for (bm::Bone& b : side.bones) {
    if (geo)
      if (const bm::Bone* g = geo->findBone(b.name)) b.mesh = g->mesh;
    part.bones.push_back(std::move(b));
  }
  return part;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  const Slot slot = fuzz::slotOfInput({reinterpret_cast<const char*>(data), size});
  const auto file = fuzz::writeInput(fuzz::scratchDir(), std::string(slotName(slot)) + ".json", data, size);
  io::PartSidecar side;
  io::Problems problems;
  if (!io::readPartSidecar(file, slot, side, problems)) return 0;
  PartAsset part = joinWithFixture(slot, std::move(side));
  if (!validatePart(part).empty()) return 0;
  (void)validateConnectionTargets(part, fuzz::fixtureAnimal());

  const std::string text = io::encodePartSidecar(part);
  const auto again = fuzz::writeInput(fuzz::scratchDir(), "again.json",
                                      reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  io::PartSidecar back;
  io::Problems backProblems;
  if (!io::readPartSidecar(again, slot, back, backProblems) ||
      io::encodePartSidecar(joinWithFixture(slot, std::move(back))) != text) {
    std::fprintf(stderr, "bm fuzz: a valid sidecar does not read back to the same text: %s\n",
                 backProblems.empty() ? "different text" : backProblems.front().str().c_str());
    std::abort();
  }
  return 0;
}
