// The rigged creature as a binary glTF (docs/formats.md, "Rigged glTF"): what `beastmaster
// assemble --rig` and the editor's Export > Rigged glTF write, so the creature poses in Blender,
// Maya or a game engine.
//
// Nodes 0..J-1 are the rig's joints (engine/rig/joints.h), in its order (parents first), each
// with its rest translation and rotation relative to its parent and `extras`
// {"slot", "bone", "length", "axis", "animal", "inserted"} (the last three as the skeleton export's;
// a helper joint adds "halfOf", its joint's name); then one node `skin` at the scene's root holding the welded skin
// (engine/skin/export_surface.h) as one skinned mesh: a primitive per part (its material named
// after the part), POSITION, NORMAL, TEXCOORD_0, JOINTS_0 and WEIGHTS_0 (at most four joints per
// vertex, engine/rig/skin_weights.h); one skin over every joint with its inverse bind matrices;
// with `boneMeshes`, each bone's triangles as a child node of its joint, `<Slot>_<Bone>_mesh`.
// Creature space: metres, +Y up, facing +Z. Deterministic bytes; passes the Khronos validator
// with no error and no warning.
#pragma once

#include <filesystem>
#include <string>

#include "engine/creature/creature_state.h"
#include "engine/document.h"
#include "engine/rig/joints.h"
#include "engine/skin/export_surface.h"
#include "io/atomic_file.h"

namespace bm::io {

struct RigGlbOptions {
  RigNaming naming = RigNaming::Default;
  bool boneMeshes = false;
  // The joints' node rotations turned by this pose (engine/rig/pose.h, by default joint names):
  // the skin and its inverse bind matrices stay at rest, so an importer shows the creature posed
  // and its rest pose is the bind pose. A name the creature lacks is an error.
  Pose pose;
};

struct RigGlbStats {
  int joints = 0;
  int vertices = 0;    // glTF vertices (a UV seam's vertices once per side)
  int boneMeshes = 0;
  double weightMilliseconds = 0;
};

// The rig of `state` and the weights of `surface`, which must be exportSurface(mergeCreature(state))
// at any smoothing level: the weights are made on the cage and carried through the levels
// (engine/rig/skin_weights.h smoothSkinWeights). False with
// `error` when there is no rig (no bones), the pose names a joint the rig lacks, the surface is not ok or empty, or a coordinate is
// not finite.
bool encodeRigGlb(const CreatureState& state, const ExportSurface& surface, const RigGlbOptions& options,
                  std::string& bytes, std::string& error, RigGlbStats* stats = nullptr);

// encodeRigGlb, then an atomic write: on any failure nothing is written.
WriteResult writeRigGlb(const std::filesystem::path& file, const CreatureState& state, const ExportSurface& surface,
                        const RigGlbOptions& options = {}, RigGlbStats* stats = nullptr);

}  // namespace bm::io
