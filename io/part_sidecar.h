// A part's sidecar (<Slot>.json, docs/formats.md "Part sidecar"): borders, bone connection
// lists and bone attributes. Internal to bm_io; library.h is the public way in.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/part.h"
#include "io/problem.h"

namespace bm::io {

// The sidecar version written and the only one read: 2 since the border vertex counts grew
// (issue 12, docs/formats.md "Slots, neighbours and border kinds"); version 1 is refused.
constexpr int kPartSidecarVersion = 2;

struct PartSidecar {
  std::vector<Border> borders;
  std::vector<ConnectionList> connections;
  std::vector<Bone> bones;  // attributes only; meshes come from the glTF
};

// Reads and type-checks the sidecar of the part in `slot`. Returns false (with problems naming
// `file` and the field) when any field is missing or of the wrong type; structural checks that
// need the meshes (index ranges, border loops) are engine/validate.h's.
bool readPartSidecar(const std::filesystem::path& file, Slot slot, PartSidecar& out, Problems& problems);

// The sidecar JSON text of `part` (deterministic, insertion-ordered).
std::string encodePartSidecar(const PartAsset& part);

}  // namespace bm::io
