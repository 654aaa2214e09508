// Internal to bm_io: the one place glTF triangle meshes are assembled for writing (part files,
// creature exports, skeletons), so every writer lays out buffers the same way and satisfies the
// Khronos validator (POSITION accessors carry min and max).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

#include "engine/mesh.h"

namespace bm::io::gltf {

// Appends the positions (float VEC3) and uint32 indices to buffer 0 (which must exist) and adds
// a mesh with one TRIANGLES primitive; `quadPairs` sets the primitive's extras.quads: consecutive
// triangle pairs are the quads (docs/formats.md). Returns the mesh index. Deterministic bytes.
int addTriangleMesh(tinygltf::Model& m, const std::string& name, const std::vector<glm::vec3>& positions,
                    const std::vector<std::uint32_t>& indices, bool quadPairs);

// One part of a mesh that shares its vertices with the others: a name (its material's), the
// index of its clay tint (io/part_tint.h) and its triangle indices into the shared vertices.
struct PartIndices {
  std::string name;
  std::size_t tint = 0;
  std::vector<std::uint32_t> indices;
};

// Appends the shared positions, and unit normals and TEXCOORD_0 when given (empty: none), once,
// then per part its indices, a material named after it and a TRIANGLES primitive (extras.quads as
// above) over the shared accessors: one mesh, each vertex once, the parts as primitives. Returns
// the mesh index.
int addPartedMesh(tinygltf::Model& m, const std::string& name, const std::vector<glm::vec3>& positions,
                  const std::vector<glm::vec3>& normals, const std::vector<glm::vec2>& uvs,
                  const std::vector<PartIndices>& parts);

// The model as binary glTF bytes (deterministic). False with `error` set when tinygltf fails.
bool encodeGlb(tinygltf::Model& model, std::string& bytes, std::string& error);

// Quad k as triangles 2k = (a, b, c) and 2k + 1 = (a, c, d), the split engine/mesh.h uses.
std::vector<std::uint32_t> quadTriangleIndices(const QuadMesh& mesh);
std::vector<std::uint32_t> triangleIndices(const TriMesh& mesh);

}  // namespace bm::io::gltf
