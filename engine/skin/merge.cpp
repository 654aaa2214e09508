// Merging parts and capping open borders (contract in merge.h).
#include "engine/skin/merge.h"

#include <algorithm>
#include <numeric>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"

namespace bm {
namespace {

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

MergedSurface mergeParts(const std::vector<MergeInput>& parts, const std::vector<Weld>& welds) {
  MergedSurface out;
  std::vector<std::uint32_t> offset(parts.size() + 1, 0);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].mesh) {
      out.error = "part " + std::to_string(i) + " ('" + parts[i].name + "') has no mesh";
      return out;
    }
    offset[i + 1] = offset[i] + static_cast<std::uint32_t>(parts[i].mesh->positions.size());
  }
  for (const Weld& w : welds) {
    if (w.partA >= parts.size() || w.partB >= parts.size() ||
        w.vertexA >= parts[w.partA].mesh->positions.size() ||
        w.vertexB >= parts[w.partB].mesh->positions.size()) {
      out.error = "weld (part " + std::to_string(w.partA) + " vertex " + std::to_string(w.vertexA) +
                  ", part " + std::to_string(w.partB) + " vertex " + std::to_string(w.vertexB) +
                  ") is out of range";
      return out;
    }
  }
  const std::uint32_t total = offset.back();
  // Union-find with the smallest global index as each class's root, so a class's merged index
  // is assigned at its first member in input order.
  std::vector<std::uint32_t> parent(total);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Weld& w : welds) {
    std::uint32_t a = findRoot(parent, offset[w.partA] + w.vertexA);
    std::uint32_t b = findRoot(parent, offset[w.partB] + w.vertexB);
    if (a == b) continue;
    if (b < a) std::swap(a, b);
    parent[b] = a;
  }
  std::vector<std::uint32_t> merged(total);
  std::vector<glm::dvec3> sum;
  std::vector<std::uint32_t> count;
  for (std::uint32_t g = 0; g < total; ++g) {
    const std::uint32_t r = findRoot(parent, g);
    if (r == g) {
      merged[g] = static_cast<std::uint32_t>(sum.size());
      sum.emplace_back(0.0);
      count.push_back(0);
    } else {
      merged[g] = merged[r];
      ++out.weldedVertices;
    }
  }
  out.vertexOf.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& pos = parts[i].mesh->positions;
    out.vertexOf[i].resize(pos.size());
    for (std::uint32_t v = 0; v < pos.size(); ++v) {
      const std::uint32_t m = merged[offset[i] + v];
      out.vertexOf[i][v] = m;
      sum[m] += glm::dvec3(pos[v]);
      ++count[m];
    }
  }
  out.mesh.positions.resize(sum.size());
  for (std::size_t m = 0; m < sum.size(); ++m)
    out.mesh.positions[m] = glm::vec3(sum[m] / static_cast<double>(count[m]));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& pos = parts[i].mesh->positions;
    for (std::uint32_t v = 0; v < pos.size(); ++v)
      out.largestWeldGap =
          std::max(out.largestWeldGap, glm::length(pos[v] - out.mesh.positions[out.vertexOf[i][v]]));
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    MergedGroup g;
    g.name = parts[i].name;
    g.firstQuad = static_cast<std::uint32_t>(out.mesh.quads.size());
    for (const auto& q : parts[i].mesh->quads) {
      std::array<std::uint32_t, 4> r;
      bool bad = false;
      for (int c = 0; c < 4; ++c) {
        if (q[c] >= out.vertexOf[i].size()) {
          out.error = "part '" + parts[i].name + "': a quad uses vertex " + std::to_string(q[c]) + ", out of range";
          out.mesh = {};
          out.groups.clear();
          return out;
        }
        r[c] = out.vertexOf[i][q[c]];
      }
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) bad = bad || r[a] == r[b];
      if (bad) {
        ++out.droppedQuads;
        continue;
      }
      out.mesh.quads.push_back(r);
    }
    g.quadCount = static_cast<std::uint32_t>(out.mesh.quads.size()) - g.firstQuad;
    out.groups.push_back(std::move(g));
  }
  out.mesh.version = 1;
  return out;
}

CapStats capWithQuads(QuadMesh& mesh) {
  CapStats stats;
  const BorderLoops loops = boundaryLoops(mesh);
  stats.loops = static_cast<int>(loops.size());
  for (const auto& loop : loops) {
    const std::size_t K = loop.size();
    if (K < 4 || K % 2 == 1) {
      ++stats.leftOpen;
      continue;
    }
    if (K % 4 == 0) {
      quad::CapOptions opt;
      opt.height = 0.0f;
      quad::addCap(mesh, loop, opt);
      ++stats.quadCaps;
      continue;
    }
    // A strip zipping the loop from both ends; boundaryLoops runs each edge the way its face
    // does, so the strip's quads run them the other way (consistent orientation).
    const std::size_t m = K / 2;
    for (std::size_t j = 0; j + 1 < m; ++j)
      mesh.quads.push_back({loop[K - 1 - j], loop[K - 2 - j], loop[j + 1], loop[j]});
    ++stats.stripCaps;
  }
  ++mesh.version;
  return stats;
}

TriMesh closedTriangles(const QuadMesh& mesh, CapStats* stats) {
  const BorderLoops loops = boundaryLoops(mesh);
  if (stats) {
    stats->fanCaps = static_cast<int>(loops.size());
    stats->leftOpen = 0;
  }
  return capBorders(mesh, loops);
}

}  // namespace bm
