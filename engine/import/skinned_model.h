// A rigged model as read from a file (io/import_gltf.h), for `beastmaster import` (issue 16):
// one skinned surface at rest and its joint hierarchy. Pure data: no file format.
// Creature space as everywhere: metres, +Y up, facing +Z, left = +X.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::import {

struct ModelJoint {
  std::string name;
  int parent = -1;        // index into SkinnedModel::joints; -1 for a root
  glm::vec3 head{0};      // where the joint sits at rest
  glm::vec3 tail{0};      // the bone's other end: its child, its stated length, or past its head
  std::string slotHint;   // extras.slot of a rig this project wrote ("" when none)
  std::string boneHint;   // extras.bone of a rig this project wrote
};

// A bone mesh present in the model, named per joint (`<joint>_mesh`): rest positions.
struct ModelBoneMesh {
  std::string name;  // the node's name without `_mesh` (this project's rig: `<Slot>_<Bone>`)
  int joint = -1;
  TriMesh mesh;
};

struct SkinnedModel {
  std::vector<glm::vec3> positions;                 // welded: one vertex per position
  std::vector<std::vector<std::uint32_t>> faces;    // polygons, counter-clockwise from outside
  std::vector<std::array<std::uint16_t, 4>> influenceJoints;  // per vertex, into `joints`
  std::vector<std::array<float, 4>> influenceWeights;         // per vertex, summing to 1
  std::vector<ModelJoint> joints;
  std::vector<ModelBoneMesh> boneMeshes;
};

}  // namespace bm::import
