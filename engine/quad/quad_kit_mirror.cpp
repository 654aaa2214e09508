// Mirror pairing and compaction of the quad kit (contracts in quad_kit.h).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"

namespace bm::quad {
namespace {

glm::vec3 mirror(const glm::vec3& p) { return {-p.x, p.y, p.z}; }

}  // namespace

MirrorPairing pairMirrorVertices(const QuadMesh& mesh, float tolerance) {
  assert(tolerance > 0.0f);
  MirrorPairing out;
  const std::size_t n = mesh.positions.size();
  out.partner.resize(n);
  out.tolerance = tolerance;
  // Hash grid with cells of the tolerance: a mirror image is found in its own cell or a
  // neighbouring one.
  const float cellSize = tolerance;
  auto cellOf = [cellSize](const glm::vec3& p) {
    return glm::ivec3(static_cast<int>(std::floor(p.x / cellSize)),
                      static_cast<int>(std::floor(p.y / cellSize)),
                      static_cast<int>(std::floor(p.z / cellSize)));
  };
  auto key = [](const glm::ivec3& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x) & 0x1fffffu) << 42) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y) & 0x1fffffu) << 21) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z) & 0x1fffffu));
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  for (std::uint32_t i = 0; i < n; ++i) grid[key(cellOf(mesh.positions[i]))].push_back(i);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec3 m = mirror(mesh.positions[i]);
    const glm::ivec3 c = cellOf(m);
    std::uint32_t best = i;
    float bestDist = tolerance;
    bool found = false;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = grid.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            const float d = glm::length(mesh.positions[j] - m);
            // Ties go to the lower index so the pairing is deterministic.
            if (d < bestDist || (d == bestDist && found && j < best)) {
              bestDist = d;
              best = j;
              found = true;
            }
          }
        }
    out.partner[i] = best;
    if (found)
      out.maxError = std::max(out.maxError, bestDist);
    else
      ++out.unmatched;
  }
  return out;
}

void symmetrize(QuadMesh& mesh, const MirrorPairing& pairing) {
  assert(pairing.partner.size() == mesh.positions.size());
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
    const std::uint32_t j = pairing.partner[i];
    if (j == i) {
      if (std::abs(2.0f * mesh.positions[i].x) <= pairing.tolerance) mesh.positions[i].x = 0.0f;
    } else if (i < j && pairing.partner[j] == i) {
      const glm::vec3 m = 0.5f * (mesh.positions[i] + mirror(mesh.positions[j]));
      mesh.positions[i] = m;
      mesh.positions[j] = mirror(m);
    }
  }
  ++mesh.version;
}

VertexLoop mirrorLoop(const MirrorPairing& pairing, const VertexLoop& loop) {
  VertexLoop out;
  out.reserve(loop.size());
  for (std::uint32_t v : loop) out.push_back(pairing.partner[v]);
  return out;
}

RingFrame mirrorFrame(const RingFrame& frame) {
  return {mirror(frame.centre), mirror(frame.tangent), mirror(frame.up)};
}

VertexLoop mirroredRingOrder(const VertexLoop& loop) {
  VertexLoop out(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k) out[k] = loop[(loop.size() - k) % loop.size()];
  return out;
}

std::vector<std::uint32_t> dropUnusedVertices(QuadMesh& mesh) {
  std::vector<char> used(mesh.positions.size(), 0);
  for (const auto& q : mesh.quads)
    for (std::uint32_t v : q) used[v] = 1;
  std::vector<std::uint32_t> remap(mesh.positions.size(), kDropped);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (used[i]) {
      remap[i] = next;
      mesh.positions[next++] = mesh.positions[i];
    }
  mesh.positions.resize(next);
  for (auto& q : mesh.quads)
    for (auto& v : q) v = remap[v];
  ++mesh.version;
  return remap;
}

void remapLoop(const std::vector<std::uint32_t>& remap, VertexLoop& loop) {
  for (auto& v : loop) v = remap[v];
}

void alignMirrorDiagonals(QuadMesh& mesh, const MirrorPairing& pairing) {
  auto key = [](std::array<std::uint32_t, 4> q) {
    std::sort(q.begin(), q.end());
    return q;
  };
  std::map<std::array<std::uint32_t, 4>, std::uint32_t> byVertices;
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) byVertices[key(mesh.quads[f])] = f;
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) {
    const auto& q = mesh.quads[f];
    const std::array<std::uint32_t, 4> image{pairing.partner[q[0]], pairing.partner[q[3]], pairing.partner[q[2]],
                                             pairing.partner[q[1]]};
    auto it = byVertices.find(key(image));
    if (it == byVertices.end() || it->second <= f) continue;
    // Only a cyclic shift of the image (the same orientation) is replaced.
    const auto& other = mesh.quads[it->second];
    bool shift = false;
    for (int r = 0; r < 4 && !shift; ++r)
      shift = other[0] == image[r] && other[1] == image[(r + 1) % 4] && other[2] == image[(r + 2) % 4];
    if (shift) mesh.quads[f] = {pairing.partner[other[0]], pairing.partner[other[3]], pairing.partner[other[2]], pairing.partner[other[1]]};
  }
}

}  // namespace bm::quad
