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
#include "engine/rig/bone_frame.h"
#include "io/atomic_file.h"

namespace bm::io {

// Bone nodes are placed by engine/rig/bone_frame.h (kept here under io:: for its callers).
using bm::BoneFrame;
using bm::boneFrame;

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
