// Internal to the skin builder (engine/builder/skin.cpp and skin_enclose.cpp): a part's skin
// while it is being built, and the step that fits it around the part's bones.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/builder/quad_kit.h"
#include "engine/builder/skin.h"
#include "engine/part.h"

namespace bm::builder::skin_detail {

struct Station {
  RingFrame frame;
  CrossSection section;
};

// A ring of a part's skin with the frame it was built on, for fitting the skin around bones.
struct FitRing {
  VertexLoop loop;
  RingFrame frame;
  float reach = 0;  // bone vertices within this axial distance belong to this ring
  int prev = -1, next = -1;  // neighbouring rings of the same tube (indices into Builder::fit)
};

// One border being built: the loop, the plane of the cut and which side the neighbour is on.
struct Cut {
  Slot neighbour;
  VertexLoop loop;
  glm::vec3 centre{0}, towardsNeighbour{0};
  float radius = 0;
};

struct Builder {
  QuadMesh mesh;
  std::vector<FitRing> fit;
  std::vector<Cut> cuts;
  std::vector<std::uint32_t> shaped;  // vertices placed one by one (bird toes): never relaxed
};

// Fits a part's skin around its bones: bones kept on their own side of every cut (any bone moved
// by over a tenth of its size is named in stats.clampedBones), rings widened where a bone reaches
// past the skin, then checked (engine/mesh_checks.h).
void enclose(Builder& b, Slot slot, std::vector<Bone>& bones, SkinStats& stats);

}  // namespace bm::builder::skin_detail
