// Reads a rigged model for `beastmaster import` (issue 16, docs/formats.md "Importing a rigged
// model"): a glTF 2.0 file (.glb or .gltf) holding one skinned mesh and its joints. The surface is
// taken at rest (each vertex through its joints' world matrices and inverse bind matrices), its
// vertices welded where they share a position (glTF splits vertices at UV seams), quads rebuilt
// from triangle pairs where the primitive says `extras.quads` (what this project writes).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/import/skinned_model.h"
#include "engine/part.h"
#include "io/atomic_file.h"

namespace bm::io {

struct ModelReadResult {
  std::optional<import::SkinnedModel> model;
  std::string error;  // "FILE: what is wrong" when model is empty
};

// Refuses, naming the file: a file that is not glTF, no mesh, a mesh without a skin (or without
// JOINTS_0 / WEIGHTS_0), several meshes (bone meshes named `<joint>_mesh` under their joint
// excepted), a primitive that is not TRIANGLES, a vertex with no weight, a non-finite number.
ModelReadResult readSkinnedModel(const std::filesystem::path& file);

// The import's mapping file (docs/formats.md "Joint mapping file"): joint name -> slot name, and
// the optional cut positions: slot name -> edge loops (import::ImportOptions::cuts).
struct JointMapResult {
  std::optional<std::vector<std::pair<std::string, std::string>>> entries;
  std::vector<std::pair<std::string, int>> cuts;
  std::string error;
};
JointMapResult readJointMap(const std::filesystem::path& file);

}  // namespace bm::io

namespace bm::io {

// Writes `animal` as a new folder `libraryDir/<id>` all or nothing: into a temporary folder
// beside it (io::writeAnimal, which validates first), renamed into place when complete. Refuses a
// folder that already exists, and removes the temporary on any failure.
WriteResult writeNewAnimal(const Animal& animal, const std::filesystem::path& libraryDir);

}  // namespace bm::io
