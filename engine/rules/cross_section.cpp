#include "engine/rules/cross_section.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace bm {
namespace {

void planeBasis(const glm::vec3& n, glm::vec3& u, glm::vec3& v) {
  glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  u = glm::normalize(glm::cross(n, a));
  v = glm::cross(n, u);
}

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

}  // namespace

glm::vec3 polygonCentroid(const std::vector<glm::vec3>& loop, const glm::vec3& normal) {
  if (loop.empty()) return glm::vec3(0);
  glm::vec3 mean(0);
  for (const glm::vec3& p : loop) mean += p;
  mean /= float(loop.size());
  glm::vec3 u, v;
  planeBasis(glm::normalize(normal), u, v);
  // Bourke's formula, in plane coordinates relative to the mean for precision.
  double area2 = 0, cx = 0, cy = 0;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 a = loop[i] - mean, b = loop[(i + 1) % n] - mean;
    double xa = glm::dot(a, u), ya = glm::dot(a, v), xb = glm::dot(b, u), yb = glm::dot(b, v);
    double cross = xa * yb - xb * ya;
    area2 += cross;
    cx += (xa + xb) * cross;
    cy += (ya + yb) * cross;
  }
  if (std::fabs(area2) < 1e-14) return mean;
  cx /= 3.0 * area2;
  cy /= 3.0 * area2;
  return mean + u * float(cx) + v * float(cy);
}

CrossSectionResult crossSectionCentres(const TriMesh& mesh, const glm::vec3& origin,
                                       const glm::vec3& dirIn, const std::vector<bool>& selected,
                                       const CrossSectionOptions& options) {
  const glm::vec3 dir = glm::normalize(dirIn);
  const size_t nv = mesh.positions.size();
  CrossSectionResult out;
  out.centres.resize(nv);
  out.fromSlice.assign(nv, false);
  std::vector<float> h(nv);
  for (size_t i = 0; i < nv; ++i) {
    h[i] = glm::dot(mesh.positions[i] - origin, dir);
    out.centres[i] = origin + dir * h[i];
  }

  // Slice heights: clusters of selected vertices by height.
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < nv; ++i)
    if (selected.empty() || selected[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return h[a] < h[b] || (h[a] == h[b] && a < b);
  });
  struct Cluster {
    float height;
    size_t begin, end;  // into order
  };
  std::vector<Cluster> clusters;
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (j < order.size() && h[order[j]] - h[order[i]] <= options.heightTolerance) ++j;
    clusters.push_back({h[order[i]], i, j});
    i = j;
  }
  out.slices = static_cast<int>(clusters.size());

  // Triangles sorted by their lowest height, for the sweep.
  const size_t nt = mesh.triangles.size();
  std::vector<float> tmin(nt), tmax(nt);
  std::vector<std::uint32_t> byMin(nt);
  for (size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    tmin[t] = std::min({h[tri[0]], h[tri[1]], h[tri[2]]});
    tmax[t] = std::max({h[tri[0]], h[tri[1]], h[tri[2]]});
    byMin[t] = static_cast<std::uint32_t>(t);
  }
  std::sort(byMin.begin(), byMin.end(), [&](std::uint32_t a, std::uint32_t b) {
    return tmin[a] < tmin[b] || (tmin[a] == tmin[b] && a < b);
  });

  std::vector<std::uint32_t> active;
  size_t next = 0;
  std::unordered_map<std::uint64_t, std::pair<int, int>> edgeSegs;  // edge -> up to two segments
  std::vector<std::array<std::uint64_t, 2>> segs;
  std::unordered_map<std::uint64_t, glm::vec3> edgePoint;
  std::vector<int> loopOfVertex(nv, -1);

  for (const Cluster& c : clusters) {
    const float H = c.height + 0.5f * options.heightTolerance;  // inside the cluster's band
    while (next < nt && tmin[byMin[next]] <= H) active.push_back(byMin[next++]);
    active.erase(std::remove_if(active.begin(), active.end(), [&](std::uint32_t t) { return tmax[t] < H; }),
                 active.end());
    edgeSegs.clear();
    segs.clear();
    edgePoint.clear();
    // A vertex is "above" when h >= H; each triangle with both kinds gives one segment between
    // the two edges that cross.
    for (std::uint32_t t : active) {
      const auto& tri = mesh.triangles[t];
      std::uint64_t crossing[2];
      int nc = 0;
      for (int e = 0; e < 3; ++e) {
        std::uint32_t a = tri[e], b = tri[(e + 1) % 3];
        bool aa = h[a] >= H, ba = h[b] >= H;
        if (aa == ba) continue;
        std::uint64_t key = edgeKey(a, b);
        if (!edgePoint.count(key)) {
          float s = (H - h[a]) / (h[b] - h[a]);
          edgePoint[key] = mesh.positions[a] + (mesh.positions[b] - mesh.positions[a]) * s;
        }
        if (nc < 2) crossing[nc++] = key;
      }
      if (nc != 2) continue;
      int id = static_cast<int>(segs.size());
      segs.push_back({crossing[0], crossing[1]});
      for (std::uint64_t k : crossing) {
        auto it = edgeSegs.find(k);
        if (it == edgeSegs.end()) edgeSegs[k] = {id, -1};
        else if (it->second.second < 0) it->second.second = id;
      }
    }
    // Chain segments into loops through shared crossing edges.
    std::vector<bool> used(segs.size(), false);
    std::vector<std::vector<glm::vec3>> loops;
    std::vector<std::vector<std::uint64_t>> loopEdges;
    for (size_t s0 = 0; s0 < segs.size(); ++s0) {
      if (used[s0]) continue;
      std::vector<glm::vec3> pts;
      std::vector<std::uint64_t> keys;
      size_t s = s0;
      std::uint64_t from = segs[s0][0];
      while (!used[s]) {
        used[s] = true;
        std::uint64_t to = segs[s][0] == from ? segs[s][1] : segs[s][0];
        pts.push_back(edgePoint[from]);
        keys.push_back(from);
        auto it = edgeSegs.find(to);
        if (it == edgeSegs.end()) break;
        int nextSeg = it->second.first == static_cast<int>(s) ? it->second.second : it->second.first;
        if (nextSeg < 0) break;
        from = to;
        s = static_cast<size_t>(nextSeg);
      }
      loops.push_back(std::move(pts));
      loopEdges.push_back(std::move(keys));
    }
    if (loops.empty()) continue;
    // Which loop each vertex of the cluster lies on: a crossing edge incident to it.
    for (size_t l = 0; l < loopEdges.size(); ++l)
      for (std::uint64_t k : loopEdges[l]) {
        std::uint32_t a = std::uint32_t(k >> 32), b = std::uint32_t(k & 0xffffffffu);
        for (std::uint32_t v : {a, b})
          if (std::fabs(h[v] - c.height) <= options.heightTolerance) loopOfVertex[v] = int(l);
      }
    std::vector<glm::vec3> centroid(loops.size());
    for (size_t l = 0; l < loops.size(); ++l) centroid[l] = polygonCentroid(loops[l], dir);
    for (size_t i = c.begin; i < c.end; ++i) {
      std::uint32_t v = order[i];
      int l = loopOfVertex[v];
      if (l < 0) {
        // A vertex on no crossing edge (e.g. a lone tip): the nearest loop's centre.
        float best = 1e30f;
        for (size_t k = 0; k < loops.size(); ++k) {
          float d = glm::length(centroid[k] - mesh.positions[v]);
          if (d < best) best = d, l = int(k);
        }
      }
      glm::vec3 cen = centroid[static_cast<size_t>(l)];
      // Keep the centre on the vertex's own plane (the slice band is `heightTolerance` thick).
      cen += dir * (h[v] - glm::dot(cen - origin, dir));
      out.centres[v] = cen;
      out.fromSlice[v] = true;
    }
    for (size_t i = c.begin; i < c.end; ++i) loopOfVertex[order[i]] = -1;
  }
  return out;
}

}  // namespace bm
