// The procedural animal builder (issue 3): a Specimen becomes an Animal with a part for each of
// the 17 slots it has (the human has no Tail part). Each part carries its all-quad skin with one
// border per neighbour slot, its bones with joints, binding, joint diameters and targets, the
// connection list for each neighbour, the bone locators and the part's frame locators
// (docs/formats.md). Deterministic: the same specimen always gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "engine/builder/specimen.h"
#include "engine/part.h"

namespace bm::builder {

struct BuildStats {
  int parts = 0;
  int skinQuads = 0;       // over all parts
  int boneTriangles = 0;   // over all parts
  int bonePointsPushed = 0;
  int bonePointsClamped = 0;
  std::vector<std::string> clampedBones;  // "<slot>/<bone>" lying across a cut (SkinStats)
};

Animal buildAnimal(const Specimen& s, BuildStats* stats = nullptr);

}  // namespace bm::builder
