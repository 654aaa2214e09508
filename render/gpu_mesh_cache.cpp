#include "render/gpu_mesh_cache.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_set>
#include <vector>

#include <glm/geometric.hpp>

namespace bm::render {

namespace {

constexpr int kFingerprintSamples = 16;
constexpr float kCreaseCosine = 0.5f;  // cos 60 degrees: see buildCpuMesh

template <class Mesh>
std::uint64_t fingerprint(const Mesh& m) {
  // FNV-1a over a few positions' bits: cheap enough to run every frame.
  std::uint64_t h = 1469598103934665603ull;
  const std::size_t n = m.positions.size();
  for (int s = 0; s < kFingerprintSamples && n > 0; ++s) {
    const glm::vec3& p = m.positions[(n - 1) * static_cast<std::size_t>(s) / (kFingerprintSamples - 1)];
    std::uint32_t bits[3];
    std::memcpy(bits, &p, sizeof bits);
    for (std::uint32_t b : bits) {
      h ^= b;
      h *= 1099511628211ull;
    }
  }
  return h;
}

std::size_t faceCount(const QuadMesh& m) { return m.quads.size(); }
std::size_t faceCount(const TriMesh& m) { return m.triangles.size(); }

struct CpuMesh {
  std::vector<float> vertices;  // position, normal
  std::vector<std::uint32_t> triangles;
  std::vector<std::uint32_t> edges;
};

// Faces with an index out of range are skipped: the loaders validate, but a bad mesh must
// never read past the vertex buffer on the GPU.
//
// Normals are smooth across edges flatter than the crease angle and split across sharper ones,
// so organic skins shade smoothly (an 8-sided tail tube turns 45 degrees per face) while box
// corners and tube caps stay crisp instead of shading like a blob. A GPU vertex is one
// (position, normal) pair: corners of a vertex that agree on the normal share it.
template <std::size_t N>
CpuMesh buildCpuMesh(const std::vector<glm::vec3>& positions,
                     const std::vector<std::array<std::uint32_t, N>>& allFaces) {
  CpuMesh c;
  const std::size_t n = positions.size();
  std::vector<std::array<std::uint32_t, N>> faces;
  faces.reserve(allFaces.size());
  for (const auto& f : allFaces)
    if (std::none_of(f.begin(), f.end(), [n](std::uint32_t i) { return i >= n; })) faces.push_back(f);

  // Area-weighted face normals (for a quad, the cross product of its diagonals) and unit ones.
  std::vector<glm::vec3> weighted(faces.size()), unit(faces.size());
  std::vector<glm::vec3> smooth(n, glm::vec3(0));
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    glm::vec3 w;
    if constexpr (N == 4)
      w = glm::cross(positions[f[2]] - positions[f[0]], positions[f[3]] - positions[f[1]]);
    else
      w = glm::cross(positions[f[1]] - positions[f[0]], positions[f[2]] - positions[f[0]]);
    weighted[fi] = w;
    float len = glm::length(w);
    unit[fi] = len > 1e-20f ? w / len : glm::vec3(0);
    for (std::uint32_t i : f) smooth[i] += w;
  }
  // Faces around each vertex (compressed rows).
  std::vector<std::uint32_t> start(n + 1, 0), around(faces.size() * N);
  for (const auto& f : faces)
    for (std::uint32_t i : f) ++start[i + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t fi = 0; fi < faces.size(); ++fi)
      for (std::uint32_t i : faces[fi]) around[fill[i]++] = static_cast<std::uint32_t>(fi);
  }

  std::vector<std::vector<std::pair<glm::vec3, std::uint32_t>>> emitted(n);  // normal -> GPU vertex
  auto gpuVertex = [&](std::uint32_t v, const glm::vec3& normal) {
    for (const auto& [nn, gi] : emitted[v])
      if (glm::dot(nn, normal) > 0.9999f) return gi;
    std::uint32_t gi = static_cast<std::uint32_t>(c.vertices.size() / 6);
    const glm::vec3& p = positions[v];
    c.vertices.insert(c.vertices.end(), {p.x, p.y, p.z, normal.x, normal.y, normal.z});
    emitted[v].push_back({normal, gi});
    return gi;
  };
  std::vector<std::uint32_t> corner(faces.size() * N);
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    for (std::size_t k = 0; k < N; ++k) {
      std::uint32_t v = faces[fi][k];
      glm::vec3 sum(0);
      for (std::uint32_t a = start[v]; a < start[v + 1]; ++a)
        if (glm::dot(unit[around[a]], unit[fi]) >= kCreaseCosine) sum += weighted[around[a]];
      if (glm::length(sum) <= 1e-20f) sum = smooth[v];  // degenerate face: fall back to smooth
      float len = glm::length(sum);
      corner[fi * N + k] = gpuVertex(v, len > 1e-20f ? sum / len : glm::vec3(0, 1, 0));
    }
    const std::uint32_t* q = &corner[fi * N];
    c.triangles.insert(c.triangles.end(), {q[0], q[1], q[2]});
    if constexpr (N == 4) c.triangles.insert(c.triangles.end(), {q[0], q[2], q[3]});
  }
  // Wireframe edges between the positions (any GPU copy of a vertex sits at the same place).
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    for (std::size_t k = 0; k < N; ++k) {
      std::uint32_t a = faces[fi][k], b = faces[fi][(k + 1) % N];
      std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      if (seen.insert(key).second) c.edges.insert(c.edges.end(), {corner[fi * N + k], corner[fi * N + (k + 1) % N]});
    }
  }
  return c;
}

CpuMesh buildCpu(const QuadMesh& m) { return buildCpuMesh<4>(m.positions, m.quads); }
CpuMesh buildCpu(const TriMesh& m) { return buildCpuMesh<3>(m.positions, m.triangles); }

void upload(GpuMesh& g, const CpuMesh& c) {
  if (!g.vao) {
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vertexBuffer);
    glGenBuffers(1, &g.triangleBuffer);
    glGenBuffers(1, &g.edgeBuffer);
  }
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vertexBuffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.vertices.size() * sizeof(float)),
               c.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.triangleBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.triangles.size() * 4),
               c.triangles.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  // The edge buffer is bound to the VAO when lines are drawn (one VAO, two index buffers).
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.edgeBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.edges.size() * 4), c.edges.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  g.triangleIndexCount = static_cast<int>(c.triangles.size());
  g.edgeIndexCount = static_cast<int>(c.edges.size());
}

}  // namespace

template <class Mesh>
const GpuMesh& GpuMeshCache::lookup(const Mesh& mesh) {
  Entry& e = entries_[&mesh];
  const std::uint64_t fp = fingerprint(mesh);
  const bool fresh = e.gpu.vao == 0;
  if (fresh || e.version != mesh.version || e.vertexCount != mesh.positions.size() ||
      e.faceCount != faceCount(mesh) || e.fingerprint != fp) {
    upload(e.gpu, buildCpu(mesh));
    e.gpu.bounds = bounds(mesh.positions);
    e.version = mesh.version;
    e.vertexCount = mesh.positions.size();
    e.faceCount = faceCount(mesh);
    e.fingerprint = fp;
    ++uploads_;
  }
  e.lastUsedFrame = frame_;
  return e.gpu;
}

const GpuMesh& GpuMeshCache::get(const QuadMesh& mesh) { return lookup(mesh); }
const GpuMesh& GpuMeshCache::get(const TriMesh& mesh) { return lookup(mesh); }

void GpuMeshCache::release(GpuMesh& g) {
  if (!g.vao) return;
  GLuint buffers[3] = {g.vertexBuffer, g.triangleBuffer, g.edgeBuffer};
  glDeleteBuffers(3, buffers);
  glDeleteVertexArrays(1, &g.vao);
  g = GpuMesh{};
}

void GpuMeshCache::forget(const void* mesh) {
  auto it = entries_.find(mesh);
  if (it == entries_.end()) return;
  release(it->second.gpu);
  entries_.erase(it);
}

void GpuMeshCache::clear() {
  for (auto& [key, e] : entries_) release(e.gpu);
  entries_.clear();
}

void GpuMeshCache::endFrame() {
  ++frame_;
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (frame_ - it->second.lastUsedFrame > static_cast<std::uint64_t>(evictAfterFrames)) {
      release(it->second.gpu);
      it = entries_.erase(it);
      ++evictions_;
    } else {
      ++it;
    }
  }
}

GpuMeshCacheStats GpuMeshCache::stats() const {
  return {static_cast<int>(entries_.size()), uploads_, evictions_};
}

GpuMeshCache::~GpuMeshCache() { clear(); }

}  // namespace bm::render
