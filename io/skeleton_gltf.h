// The evaluated skeleton as a binary glTF (docs/formats.md, "Skeleton glTF"): what
// `beastmaster assemble --skeleton` writes for rigging in other tools.
//
// One root node per placed part, named `<Slot>`, identity transform; under it one node per bone,
// named `<Slot>/<Bone>`, translated to the bone's base point with its triangle mesh relative to
// that point (so a tool that rotates the node pivots the bone about its joint). Node `extras`:
// {"length": metres, "axis": [x, y, z] unit, "animal": id, "inserted": bool}. Creature space:
// metres, +Y up, facing +Z. POSITION float VEC3 with exact min/max, indices UNSIGNED_INT; the
// file passes the Khronos glTF validator with no errors. Deterministic bytes.
#pragma once

#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"
#include "io/atomic_file.h"

namespace bm::io {

// Where a bone starts, which way it runs and how long it is, from its deform joints:
//   proximal -> distal   long bones (base at proximal)
//   back -> front        vertebrae and sternum (base at the midpoint of back and front)
//   base -> tip          skull, mandible (base at the occipital condyles)
//   head -> tip          ribs
//   dorsal -> glenoid    scapula
// Any other bone (pelvis, a bone without those joints, or one whose two joints coincide): base at
// the vertex centroid, axis along the vertices' principal direction (sign: its largest component
// positive), length the vertices' extent along it. `axis` is always unit; a mesh without vertices
// gives base 0, axis +Z, length 0.
struct BoneFrame {
  glm::vec3 base{0};
  glm::vec3 axis{0, 0, 1};
  float length = 0;
};
BoneFrame boneFrame(const BoneState& bone);

struct SkeletonGlbStats {
  int parts = 0;
  int bones = 0;
  size_t bytes = 0;
};

// Encodes every placed part's bones. Returns false with `error` naming the bone when the state
// cannot be written (a non-finite vertex, an index out of range, geometry over 64 MiB).
bool encodeSkeletonGlb(const CreatureState& state, std::string& bytes, std::string& error,
                       SkeletonGlbStats* stats = nullptr);

// encodeSkeletonGlb, then an atomic write: on any failure nothing is written and the previous
// file, if any, is untouched.
WriteResult writeSkeletonGlb(const std::filesystem::path& file, const CreatureState& state,
                             SkeletonGlbStats* stats = nullptr);

}  // namespace bm::io
