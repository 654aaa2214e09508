// The surface a mesh export writes (contract in export_surface.h).
#include "engine/skin/export_surface.h"

#include <algorithm>
#include <map>
#include <utility>

#include "engine/skin/limit_surface.h"
#include "engine/skin/subdivide.h"

namespace bm {
namespace {

// One level of the UV layout, following subdivideCatmullClark's numbering (subdivide.h): vertices
// [0, V) original, [V, V + E) edge points in (smaller, larger) edge order, then face points.
UvLayout subdivideUvs(const QuadMesh& parent, const UvLayout& uv, const QuadMesh& child) {
  const std::uint32_t v = static_cast<std::uint32_t>(parent.positions.size());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& q : parent.quads)
    for (int k = 0; k < 4; ++k) edges.push_back(std::minmax(q[k], q[(k + 1) % 4]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const std::uint32_t e = static_cast<std::uint32_t>(edges.size());
  UvLayout out;
  out.uvs = uv.uvs;  // original corners keep their UV index
  out.islands = uv.islands;
  for (UvIsland& i : out.islands) i.quads *= 4;
  out.splits = uv.splits;
  out.quads.resize(child.quads.size());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edgeUv;
  for (std::size_t k = 0; k < parent.quads.size(); ++k) {
    const auto& pq = parent.quads[k];
    const auto& pu = uv.quads[k];
    auto uvAt = [&](std::uint32_t vertex) {
      for (int c = 0; c < 4; ++c)
        if (pq[c] == vertex) return pu[c];
      return pu[0];
    };
    const std::uint32_t centre = static_cast<std::uint32_t>(out.uvs.size());
    out.uvs.push_back((uv.uvs[pu[0]] + uv.uvs[pu[1]] + uv.uvs[pu[2]] + uv.uvs[pu[3]]) * 0.25f);
    for (std::size_t c = 4 * k; c < 4 * k + 4; ++c)
      for (int corner = 0; corner < 4; ++corner) {
        const std::uint32_t w = child.quads[c][corner];
        std::uint32_t& target = out.quads[c][corner];
        if (w < v) {
          target = uvAt(w);
        } else if (w < v + e) {
          const std::uint32_t a = uvAt(edges[w - v].first), b = uvAt(edges[w - v].second);
          auto [it, fresh] = edgeUv.emplace(std::minmax(a, b), static_cast<std::uint32_t>(out.uvs.size()));
          if (fresh) out.uvs.push_back((uv.uvs[a] + uv.uvs[b]) * 0.5f);
          target = it->second;
        } else {
          target = centre;
        }
      }
  }
  return out;
}

}  // namespace

ExportSurface exportSurface(const MergedSurface& welded, const ExportSurfaceOptions& options) {
  ExportSurface out;
  out.smoothLevels = options.smoothLevels;
  if (!welded.ok()) {
    out.error = welded.error;
    return out;
  }
  if (options.smoothLevels < 0 || options.smoothLevels > kMaxSmoothLevels) {
    out.error = "smooth levels " + std::to_string(options.smoothLevels) + ": expected 0 to " + std::to_string(kMaxSmoothLevels);
    return out;
  }
  out.surface = welded;
  if (options.uvs) out.uv = unwrapGroups(welded.mesh, welded.groups);
  for (int level = 0; level < options.smoothLevels; ++level) {
    SubdivideStats st;
    QuadMesh next = subdivideCatmullClark(out.surface.mesh, 1, nullptr, &st);
    if (st.levels != 1 || next.quads.size() != 4 * out.surface.mesh.quads.size()) {
      out.error = "the skin cannot be smoothed: " + (st.problem.empty() ? std::string("subdivision refused it") : st.problem);
      return out;
    }
    if (options.uvs) out.uv = subdivideUvs(out.surface.mesh, out.uv, next);
    out.surface.mesh = std::move(next);
    for (MergedGroup& g : out.surface.groups) g.firstQuad *= 4, g.quadCount *= 4;
  }
  if (options.smoothLevels > 0) moveToLimit(out.surface.mesh);
  if (options.normals) {
    out.normals = vertexNormals(out.surface.mesh);
    for (glm::vec3& n : out.normals)
      if (n == glm::vec3(0.0f)) n = {0, 1, 0};
  }
  return out;
}

}  // namespace bm
