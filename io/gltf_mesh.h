// Internal to bm_io: the one place glTF triangle meshes are assembled for writing (part files,
// creature exports, skeletons), so every writer lays out buffers the same way and satisfies the
// Khronos validator (POSITION accessors carry min and max).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

#include "engine/mesh.h"
#include "engine/skin/export_surface.h"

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

// glTF vertices for a set of groups of an export surface: one per (vertex, UV) pair their quads
// use, in order of first use, with the attributes the surface has (glTF's UV origin is the image's
// top left: v -> 1 - v). `source[i]` is the surface vertex glTF vertex i stands for.
struct SurfaceVertices {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> index;
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<std::uint32_t> source;

  std::uint32_t of(const ExportSurface& s, std::uint32_t quad, int corner);
  // The group's quads as triangles (a, b, c), (a, c, d) over these vertices.
  std::vector<std::uint32_t> triangles(const ExportSurface& s, const MergedGroup& g);
};

// Adds JOINTS_0 (UNSIGNED_SHORT VEC4) and WEIGHTS_0 (FLOAT VEC4), one per vertex, to every
// primitive of mesh `mesh`.
void addSkinAttributes(tinygltf::Model& m, int mesh, const std::vector<std::array<std::uint16_t, 4>>& joints,
                       const std::vector<std::array<float, 4>>& weights);

// A MAT4 float accessor (column-major, as glm stores them) with no buffer view target, for a
// skin's inverse bind matrices. Returns the accessor.
int addMatrixAccessor(tinygltf::Model& m, const std::vector<std::array<float, 16>>& matrices);

// The model as binary glTF bytes (deterministic). False with `error` set when tinygltf fails.
bool encodeGlb(tinygltf::Model& model, std::string& bytes, std::string& error);

// Quad k as triangles 2k = (a, b, c) and 2k + 1 = (a, c, d), the split engine/mesh.h uses.
std::vector<std::uint32_t> quadTriangleIndices(const QuadMesh& mesh);
std::vector<std::uint32_t> triangleIndices(const TriMesh& mesh);

}  // namespace bm::io::gltf
