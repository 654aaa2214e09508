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

namespace {

// What is wrong with the inputs (a part without a mesh, a weld out of range); empty when nothing.
std::string checkInputs(const std::vector<MergeInput>& parts, const std::vector<Weld>& welds) {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!parts[i].mesh) return "part " + std::to_string(i) + " ('" + parts[i].name + "') has no mesh";
  for (const Weld& w : welds)
    if (w.partA >= parts.size() || w.partB >= parts.size() || w.vertexA >= parts[w.partA].mesh->positions.size() ||
        w.vertexB >= parts[w.partB].mesh->positions.size())
      return "weld (part " + std::to_string(w.partA) + " vertex " + std::to_string(w.vertexA) + ", part " +
             std::to_string(w.partB) + " vertex " + std::to_string(w.vertexB) + ") is out of range";
  return {};
}

// Each input vertex's merged index (by global index: part offset + vertex), welded classes found
// by union-find with the smallest global index as each class's root, so that a class's merged
// index is assigned at its first member in input order. `classes` gets the number of classes.
std::vector<std::uint32_t> weldClasses(const std::vector<std::uint32_t>& offset, const std::vector<Weld>& welds,
                                       std::uint32_t& classes, int& welded) {
  const std::uint32_t total = offset.back();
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
  classes = 0;
  for (std::uint32_t g = 0; g < total; ++g) {
    const std::uint32_t r = findRoot(parent, g);
    if (r == g) {
      merged[g] = classes++;
    } else {
      merged[g] = merged[r];
      ++welded;
    }
  }
  return merged;
}

// Each merged vertex at the mean of the inputs welded into it; the largest distance from an
// input vertex to its merged one.
void placeMerged(const std::vector<MergeInput>& parts, std::uint32_t classes, MergedSurface& out) {
  std::vector<glm::dvec3> sum(classes, glm::dvec3(0.0));
  std::vector<std::uint32_t> count(classes, 0);
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::uint32_t v = 0; v < parts[i].mesh->positions.size(); ++v) {
      sum[out.vertexOf[i][v]] += glm::dvec3(parts[i].mesh->positions[v]);
      ++count[out.vertexOf[i][v]];
    }
  out.mesh.positions.resize(classes);
  for (std::size_t m = 0; m < classes; ++m) out.mesh.positions[m] = glm::vec3(sum[m] / static_cast<double>(count[m]));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& pos = parts[i].mesh->positions;
    for (std::uint32_t v = 0; v < pos.size(); ++v)
      out.largestWeldGap = std::max(out.largestWeldGap, glm::length(pos[v] - out.mesh.positions[out.vertexOf[i][v]]));
  }
}

// Part i's quads in merged indices, as group i; a quad that welding collapsed is dropped.
// Returns false (with out.error) on a quad with a vertex out of range.
bool addQuads(const MergeInput& part, std::size_t i, MergedSurface& out) {
  MergedGroup g;
  g.name = part.name;
  g.firstQuad = static_cast<std::uint32_t>(out.mesh.quads.size());
  for (const auto& q : part.mesh->quads) {
    std::array<std::uint32_t, 4> r;
    for (int c = 0; c < 4; ++c) {
      if (q[c] >= out.vertexOf[i].size()) {
        out.error = "part '" + part.name + "': a quad uses vertex " + std::to_string(q[c]) + ", out of range";
        return false;
      }
      r[c] = out.vertexOf[i][q[c]];
    }
    bool collapsed = false;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) collapsed = collapsed || r[a] == r[b];
    if (collapsed) {
      ++out.droppedQuads;
      continue;
    }
    out.mesh.quads.push_back(r);
  }
  g.quadCount = static_cast<std::uint32_t>(out.mesh.quads.size()) - g.firstQuad;
  out.groups.push_back(std::move(g));
  return true;
}

}  // namespace

MergedSurface mergeParts(const std::vector<MergeInput>& parts, const std::vector<Weld>& welds) {
  MergedSurface out;
  out.error = checkInputs(parts, welds);
  if (!out.error.empty()) return out;
  std::vector<std::uint32_t> offset(parts.size() + 1, 0);
  for (std::size_t i = 0; i < parts.size(); ++i)
    offset[i + 1] = offset[i] + static_cast<std::uint32_t>(parts[i].mesh->positions.size());
  std::uint32_t classes = 0;
  const std::vector<std::uint32_t> merged = weldClasses(offset, welds, classes, out.weldedVertices);
  out.vertexOf.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i)
    out.vertexOf[i].assign(merged.begin() + offset[i], merged.begin() + offset[i + 1]);
  placeMerged(parts, classes, out);
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!addQuads(parts[i], i, out)) {
      out.mesh = {};
      out.groups.clear();
      return out;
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
