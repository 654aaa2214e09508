// GPU copies of engine meshes, kept apart from the meshes themselves (style.md habit 4): an
// entry is keyed by the mesh's address and rebuilt when its `version`, its vertex or face count,
// or a sample of its positions changes. The sample (16 evenly spaced vertices) catches a freed
// mesh's address being reused by another mesh with the same version, which loaded assets
// (all version 0) would otherwise hit.
//
// Contract: needs the owning GL context current for every call and for destruction. get() is
// O(1) for an unchanged mesh and O(faces x valence) when it uploads. Entries not used for
// `evictAfterFrames` calls of endFrame() are freed.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "engine/mesh.h"

namespace bm::render {

struct GpuMesh {
  unsigned vao = 0;
  unsigned vertexBuffer = 0;    // interleaved position, normal (6 floats per vertex); a vertex is
                                // split where faces meet at more than 60 degrees (crisp creases)
  unsigned triangleBuffer = 0;  // triangle indices (quads split as engine/mesh.h triangulate)
  unsigned edgeBuffer = 0;      // unique quad or triangle edges, as GL_LINES pairs
  int triangleIndexCount = 0;
  int edgeIndexCount = 0;
  Aabb bounds;  // of the mesh's positions, in mesh space
};

struct GpuMeshCacheStats {
  int entries = 0;
  int uploads = 0;  // since the cache was made
  int evictions = 0;
};

class GpuMeshCache {
 public:
  GpuMeshCache() = default;
  ~GpuMeshCache();
  GpuMeshCache(const GpuMeshCache&) = delete;
  GpuMeshCache& operator=(const GpuMeshCache&) = delete;

  // Skin: the wireframe edges are the quads' edges, never the triangle diagonals.
  const GpuMesh& get(const QuadMesh& mesh);
  const GpuMesh& get(const TriMesh& mesh);
  void forget(const void* mesh);  // drop one entry now (e.g. before the mesh is destroyed)
  void clear();
  void endFrame();
  GpuMeshCacheStats stats() const;

  int evictAfterFrames = 600;

 private:
  struct Entry {
    GpuMesh gpu;
    std::uint64_t version = 0;
    std::size_t vertexCount = 0, faceCount = 0;
    std::uint64_t fingerprint = 0;
    std::uint64_t lastUsedFrame = 0;
  };
  template <class Mesh>
  const GpuMesh& lookup(const Mesh& mesh);
  static void release(GpuMesh& g);
  std::unordered_map<const void*, Entry> entries_;
  std::uint64_t frame_ = 0;
  int uploads_ = 0;
  int evictions_ = 0;
};

}  // namespace bm::render
