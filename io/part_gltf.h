// A part's glTF file (<Slot>.glb, or <Slot>.gltf with its buffers beside it): the skin mesh,
// the bone meshes and the locators, named as docs/formats.md ("Part glTF") says.
// Internal to bm_io; library.h is the public way in.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/part.h"
#include "io/problem.h"

namespace bm::io {

// Hard limits against absurd or hostile files; anything bigger is refused with a problem.
inline constexpr std::uint64_t kMaxBufferBytes = 64ull << 20;
inline constexpr std::uint64_t kMaxAccessorCount = 10'000'000;
inline constexpr std::uint64_t kMaxGltfFileBytes = kMaxBufferBytes + (16ull << 20);

struct PartGeometry {
  QuadMesh skin;
  std::vector<Bone> bones;  // name and mesh only; the sidecar supplies the rest
  std::vector<Locator> locators;
};

// Reads the geometry of the part in `slot` from `file`. Every external URI must resolve inside
// `animalDir`; nothing outside it is opened. Returns false with problems (file = `file`) when
// the file cannot be used; problems that leave the geometry usable are appended as well.
bool readPartGeometry(const std::filesystem::path& file, const std::filesystem::path& animalDir,
                      Slot slot, PartGeometry& out, Problems& problems);

// Encodes the part's skin, bones and locators as a binary glTF (deterministic bytes).
// Returns false with `error` set when the part cannot be encoded.
bool encodePartGlb(const PartAsset& part, std::string& bytes, std::string& error);

// Why `uri` (as written in the file) may not be used from a file in `animalDir`; empty when
// it is fine: relative, no "..", inside the folder even after following symlinks, and a
// data: URI no larger than kMaxBufferBytes.
std::string checkUri(const std::string& uri, const std::filesystem::path& animalDir);

}  // namespace bm::io
