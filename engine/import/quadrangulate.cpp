#include "engine/import/quadrangulate.h"

#include <algorithm>
#include <array>
#include <map>

#include <glm/geometric.hpp>

#include "engine/import/edge_faces.h"

namespace bm::import {
namespace {

// The influences of several vertices averaged: the four largest joints kept, summing to 1.
struct InfluenceMix {
  std::map<std::uint16_t, float> sum;
  void add(const SkinnedModel& m, std::uint32_t v, float w = 1.0f) {
    for (int k = 0; k < 4; ++k)
      if (m.influenceWeights[v][k] > 0) sum[m.influenceJoints[v][k]] += w * m.influenceWeights[v][k];
  }
  void store(SkinnedModel& out) const {
    std::vector<std::pair<float, std::uint16_t>> byWeight;
    for (const auto& [j, w] : sum) byWeight.push_back({-w, j});
    std::sort(byWeight.begin(), byWeight.end());
    std::array<std::uint16_t, 4> j{};
    std::array<float, 4> w{};
    float total = 0;
    for (std::size_t k = 0; k < 4 && k < byWeight.size(); ++k) {
      j[k] = byWeight[k].second;
      w[k] = -byWeight[k].first;
      total += w[k];
    }
    for (float& x : w) x = total > 0 ? x / total : 0;
    out.influenceJoints.push_back(j);
    out.influenceWeights.push_back(w);
  }
};

// A triangulated quad mesh (what glTF exporters write) back to its quads: every pair of
// triangles sharing an edge is a candidate quad, scored by how far its corners are from right
// angles; the best are taken first, each triangle once. Faces left without a partner stay.
std::vector<std::vector<std::uint32_t>> pairedTriangles(const SkinnedModel& m) {
  // A candidate whose worst corner has |cos| above this is no quad (a corner under ~25 degrees
  // or a fold).
  constexpr float kMaxCornerCos = 0.9f;
  const EdgeFaces e = edgeFaces(m.faces);
  struct Candidate {
    float score;
    std::uint32_t f, g;
    std::array<std::uint32_t, 4> quad;
  };
  std::vector<Candidate> cands;
  for (const auto& [d, fs] : e.faces) {
    if (fs.size() != 2 || m.faces[fs[0]].size() != 3 || m.faces[fs[1]].size() != 3) continue;
    const auto& t = m.faces[fs[0]];
    int k = 0;
    while (k < 3 && (t[k] == d.first || t[k] == d.second)) ++k;
    std::uint32_t other = t[k];
    for (std::uint32_t v : m.faces[fs[1]])
      if (v != d.first && v != d.second) other = v;
    if (k == 3 || other == t[k]) continue;
    const std::array<std::uint32_t, 4> q{t[k], t[(k + 1) % 3], other, t[(k + 2) % 3]};
    float worst = 0;
    for (int c = 0; c < 4; ++c) {
      const glm::vec3 p = m.positions[q[c]];
      const glm::vec3 a = m.positions[q[(c + 1) % 4]] - p, b = m.positions[q[(c + 3) % 4]] - p;
      const float la = glm::length(a), lb = glm::length(b);
      worst = std::max(worst, la > 0 && lb > 0 ? std::abs(glm::dot(a, b)) / (la * lb) : 1.0f);
    }
    if (worst <= kMaxCornerCos) cands.push_back({worst, fs[0], fs[1], q});
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    return x.score != y.score ? x.score < y.score : (x.f != y.f ? x.f < y.f : x.g < y.g);
  });
  std::vector<bool> used(m.faces.size(), false);
  std::vector<std::vector<std::uint32_t>> out;
  for (const Candidate& c : cands) {
    if (used[c.f] || used[c.g]) continue;
    used[c.f] = used[c.g] = true;
    out.push_back({c.quad.begin(), c.quad.end()});
  }
  for (std::uint32_t f = 0; f < m.faces.size(); ++f)
    if (!used[f]) out.push_back(m.faces[f]);
  return out;
}

}  // namespace

SkinnedModel quadrangulated(const SkinnedModel& input, bool* subdivided) {
  SkinnedModel paired;
  const bool anyTriangle = std::any_of(input.faces.begin(), input.faces.end(), [](const auto& f) { return f.size() == 3; });
  if (anyTriangle) {
    paired = input;
    paired.faces = pairedTriangles(input);
  }
  const SkinnedModel& m = anyTriangle ? paired : input;
  const bool allQuads = std::all_of(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() == 4; });
  if (subdivided) *subdivided = !allQuads;
  if (allQuads) return m;
  SkinnedModel out;
  out.joints = m.joints;
  out.boneMeshes = m.boneMeshes;
  const std::size_t nv = m.positions.size();
  // Face points, then edge points, then the moved original vertices (Catmull-Clark 1978).
  std::vector<glm::vec3> facePoint(m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    for (std::uint32_t v : m.faces[f]) facePoint[f] += m.positions[v];
    facePoint[f] /= static_cast<float>(m.faces[f].size());
  }
  const EdgeFaces e = edgeFaces(m.faces);
  std::vector<glm::vec3> faceSum(nv, glm::vec3(0)), edgeSum(nv, glm::vec3(0));
  std::vector<int> valence(nv, 0), faceCount(nv, 0);
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (std::uint32_t v : m.faces[f]) faceSum[v] += facePoint[f], faceCount[v]++;
  for (const auto& [edge, fs] : e.faces) {
    const glm::vec3 mid = 0.5f * (m.positions[edge.first] + m.positions[edge.second]);
    edgeSum[edge.first] += mid, edgeSum[edge.second] += mid;
    valence[edge.first]++, valence[edge.second]++;
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const float n = static_cast<float>(std::max(valence[v], 1));
    const glm::vec3 q = faceSum[v] / float(std::max(faceCount[v], 1)), r = edgeSum[v] / n;
    out.positions.push_back((q + 2.0f * r + (n - 3.0f) * m.positions[v]) / n);
    out.influenceJoints.push_back(m.influenceJoints[v]);
    out.influenceWeights.push_back(m.influenceWeights[v]);
  }
  std::map<Edge, std::uint32_t> edgePoint;
  for (const auto& [edge, fs] : e.faces) {
    glm::vec3 p = m.positions[edge.first] + m.positions[edge.second];
    for (std::uint32_t f : fs) p += facePoint[f];
    edgePoint[edge] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(p / float(2 + fs.size()));
    InfluenceMix mix;
    mix.add(m, edge.first), mix.add(m, edge.second);
    mix.store(out);
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto fp = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(facePoint[f]);
    InfluenceMix mix;
    for (std::uint32_t v : m.faces[f]) mix.add(m, v);
    mix.store(out);
    const std::size_t n = m.faces[f].size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t prev = m.faces[f][(i + n - 1) % n], v = m.faces[f][i], nxt = m.faces[f][(i + 1) % n];
      out.faces.push_back({v, edgePoint[undirected(v, nxt)], fp, edgePoint[undirected(prev, v)]});
    }
  }
  return out;
}

}  // namespace bm::import
