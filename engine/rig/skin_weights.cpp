// Bone heat skin weights (method in skin_weights.h).
#include "engine/rig/skin_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <initializer_list>
#include <queue>

#include <Eigen/Sparse>
#include <glm/geometric.hpp>

#include "engine/skin/subdivide.h"

namespace bm {
namespace {

// Distances to the source joint are clamped to this (metres) so a vertex lying on a bone's axis
// does not get an infinite heat: a tenth of a millimetre.
constexpr double kMinSourceDistance = 1e-4;
// The distance a vertex's heat is computed from is at least this share of its mean edge length.
// Heat H = kHeat / d^2 blends two sources over a band about d wide, so where the skin lies
// closer to its bone than an edge is long (a claw's sheath 2 mm over its bone, edges of 2 cm)
// the blend would end within one edge and the weights jump from one joint to the next; with the
// floor the band spans about an edge. Elsewhere (skin a few edges thick over its bones) the
// floor is below d and changes nothing.
constexpr double kHeatDistanceOfEdge = 0.5;
// Across a helper's bend, the joint's side turns with the joint alone, not with its children,
// once this share of the vertex's bend weight is on the parent's side (less: handed over in
// proportion, so weights do not jump). The wrist's skin is heated by the metacarpals, whose
// segments lie nearer than the short hand joint's; blended with the helper at half the wrist's
// turn, a finger that also turns about its own base pulled the skin in towards the hinge (the
// dragon's folded wrist kept 0.60 of its girth, 0.74 with the hand-over, which is the helper's
// cos(A/4) for a fold of A = 168 degrees). A quarter: the middle of the blend zone's far half.
constexpr double kHandOverShare = 0.25;
// Heat below this is treated as none when keeping a vertex's largest weights (far below kMinWeight).
constexpr double kNegligibleHeat = 1e-6;

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

std::uint32_t bit(Slot s) { return 1u << static_cast<unsigned>(s); }

// The slots a joint of slot s may weigh on: its own and its neighbours'.
std::uint32_t reach(Slot s) {
  std::uint32_t m = bit(s);
  for (Slot n : allPartSlots())
    if (areNeighbours(s, n)) m |= bit(n);
  return m;
}

struct Source {
  std::vector<int> joint;        // per vertex: its heat source
  std::vector<double> distance;  // per vertex: to that joint
};

Source sources(const Rig& rig, const QuadMesh& mesh, const std::vector<std::uint32_t>& slots) {
  Source src;
  src.joint.assign(mesh.positions.size(), 0);
  src.distance.assign(mesh.positions.size(), kMinSourceDistance);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    float best = std::numeric_limits<float>::infinity();
    for (int pass = 0; pass < 2 && !std::isfinite(best); ++pass)
      for (std::size_t j = 0; j < rig.joints.size(); ++j) {
        const RigJoint& r = rig.joints[j];
        if (r.helper() || (pass == 0 && !(slots[v] & bit(r.slot)))) continue;
        const float d = segmentDistance(mesh.positions[v], r.head, r.tail);
        if (d < best) best = d, src.joint[v] = int(j);
      }
    src.distance[v] = std::max(double(best), kMinSourceDistance);
  }
  return src;
}

// L + A H, and the diagonal A H (the right-hand side's scale).
struct System {
  Eigen::SparseMatrix<double> matrix;
  std::vector<double> heat;  // A_i H_i, or 1 for a vertex no quad uses (it takes its source alone)
};

System heatSystem(const QuadMesh& mesh, const Source& src) {
  const std::size_t n = mesh.positions.size();
  std::vector<double> area(n, 0.0), diag(n, 0.0), edgeSum(n, 0.0), edges(n, 0.0);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(mesh.quads.size() * 8 + n);
  for (const auto& q : mesh.quads) {
    const glm::dvec3 p[4] = {mesh.positions[q[0]], mesh.positions[q[1]], mesh.positions[q[2]], mesh.positions[q[3]]};
    const double a = 0.5 * glm::length(glm::cross(p[2] - p[0], p[3] - p[1]));
    for (int k = 0; k < 4; ++k) {
      area[q[k]] += a / 4;
      const std::uint32_t i = q[k], j = q[(k + 1) % 4];
      const double len2 = glm::dot(p[(k + 1) % 4] - p[k], p[(k + 1) % 4] - p[k]);
      if (i == j || !(len2 > 0)) continue;
      edgeSum[i] += std::sqrt(len2), edgeSum[j] += std::sqrt(len2), edges[i] += 1, edges[j] += 1;
      const double w = 0.5 * a / len2;
      t.emplace_back(int(i), int(j), -w);
      t.emplace_back(int(j), int(i), -w);
      diag[i] += w;
      diag[j] += w;
    }
  }
  System s;
  s.heat.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double d = std::max(src.distance[v], edges[v] > 0 ? kHeatDistanceOfEdge * edgeSum[v] / edges[v] : 0.0);
    s.heat[v] = area[v] > 0 ? area[v] * kHeat / (d * d) : 1.0;
    t.emplace_back(int(v), int(v), diag[v] + s.heat[v]);
  }
  s.matrix.resize(int(n), int(n));
  s.matrix.setFromTriplets(t.begin(), t.end());
  return s;
}

// Keeps a vertex's largest candidates, largest first (ties: the lower joint).
struct Candidates {
  std::array<double, kMaxInfluences> w{};
  std::array<int, kMaxInfluences> j{};
  int count = 0;
  void offer(double weight, int joint) {
    int at = count;
    while (at > 0 && weight > w[std::size_t(at - 1)]) --at;
    if (at >= kMaxInfluences) return;
    for (int k = std::min(count, kMaxInfluences - 1); k > at; --k) w[std::size_t(k)] = w[std::size_t(k - 1)], j[std::size_t(k)] = j[std::size_t(k - 1)];
    w[std::size_t(at)] = weight;
    j[std::size_t(at)] = joint;
    count = std::min(count + 1, kMaxInfluences);
  }
};

VertexWeights finish(const Candidates& c, int source) {
  VertexWeights out;
  double sum = 0;
  for (int k = 0; k < c.count; ++k)
    if (c.w[std::size_t(k)] >= kMinWeight * c.w[0]) sum += c.w[std::size_t(k)], ++out.count;
  if (out.count == 0 || !(sum > 0)) {
    out.count = 1;
    out.joint[0] = std::uint16_t(source);
    out.weight[0] = 1.0f;
    return out;
  }
  float rest = 0;
  for (int k = out.count - 1; k >= 1; --k) {
    out.joint[std::size_t(k)] = std::uint16_t(c.j[std::size_t(k)]);
    out.weight[std::size_t(k)] = float(c.w[std::size_t(k)] / sum);
    rest += out.weight[std::size_t(k)];
  }
  out.joint[0] = std::uint16_t(c.j[0]);
  out.weight[0] = 1.0f - rest;  // the float sum is 1 as nearly as floats allow
  return out;
}

// Each vertex's neighbours along the quads' edges.
using Adjacency = std::vector<std::vector<std::uint32_t>>;

Adjacency adjacency(const QuadMesh& mesh) {
  Adjacency next(mesh.positions.size());
  for (const auto& q : mesh.quads)
    for (std::size_t k = 0; k < 4; ++k) {
      next[q[k]].push_back(q[(k + 1) % 4]);
      next[q[(k + 1) % 4]].push_back(q[k]);
    }
  return next;
}

// Per vertex, how much of a joint of slot `s` it keeps: 0 on every vertex the joint may not weigh
// on (a vertex of a part outside the joint's reach, seam vertices of such a part included),
// rising smoothly to 1 over `fade` metres of surface (edge paths) away from them.
std::vector<double> reachFactor(const QuadMesh& mesh, const Adjacency& next, const std::vector<std::uint32_t>& slots,
                                Slot s, double fade) {
  const std::uint32_t allowed = reach(s);
  const std::size_t n = mesh.positions.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (std::size_t v = 0; v < n; ++v)
    if (slots[v] & ~allowed) dist[v] = 0, open.push({0.0, std::uint32_t(v)});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v] || d >= fade) continue;
    for (std::uint32_t w : next[v]) {
      const double nd = d + glm::length(glm::dvec3(mesh.positions[w]) - glm::dvec3(mesh.positions[v]));
      if (nd < dist[w]) dist[w] = nd, open.push({nd, w});
    }
  }
  std::vector<double> f(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double t = std::min(dist[v] / fade, 1.0);
    f[v] = t * t * (3 - 2 * t);
  }
  return f;
}

// The fade of a slot's joints: the mean distance of its own vertices to their source joints,
// about the skin's thickness over its bones.
double fadeOf(Slot s, const std::vector<std::uint32_t>& slots, const Source& src) {
  double sum = 0;
  int count = 0;
  for (std::size_t v = 0; v < slots.size(); ++v)
    if (slots[v] == bit(s)) sum += src.distance[v], ++count;
  return count ? std::max(sum / count, kMinSourceDistance) : kMinSourceDistance;
}

// The weighted mean of a few vertices' weights, four largest kept.
VertexWeights blend(std::initializer_list<const VertexWeights*> from) {
  std::array<std::pair<int, double>, kMaxInfluences * 4> sum{};
  int n = 0;
  const double share = 1.0 / double(from.size());
  for (const VertexWeights* w : from)
    for (int k = 0; k < w->count; ++k) {
      int at = 0;
      while (at < n && sum[std::size_t(at)].first != w->joint[std::size_t(k)]) ++at;
      if (at == n) sum[std::size_t(n++)] = {w->joint[std::size_t(k)], 0.0};
      sum[std::size_t(at)].second += share * double(w->weight[std::size_t(k)]);
    }
  std::sort(sum.begin(), sum.begin() + n, [](const auto& a, const auto& b) { return a.first < b.first; });
  Candidates c;
  for (int k = 0; k < n; ++k) c.offer(sum[std::size_t(k)].second, sum[std::size_t(k)].first);
  return finish(c, (*from.begin())->joint[0]);
}

// Moves the blend across each helper's joint onto the helper (joints.h, "Helper joints"): of a
// vertex's weight a on the joint's parent and b on the joint and below it, min(a, b) from each
// side goes to the helper, the side below scaled down evenly, and of what stays below on the
// joint's descendants a share min(1, a / (a + b) / kHandOverShare) goes to the joint itself. A
// vertex half on each side turns with the helper alone (the bend's middle at half the angle); one
// on a single side is unchanged; the sum stays 1. Then the four largest are kept as everywhere.
void shareWithHelpers(const Rig& rig, std::vector<VertexWeights>& vertices) {
  for (std::size_t h = 0; h < rig.joints.size(); ++h) {
    const int of = rig.joints[h].halfOf;
    if (of < 0) continue;
    const int parent = rig.joints[h].parent;
    std::vector<char> below(rig.joints.size(), 0);
    below[std::size_t(of)] = 1;
    for (std::size_t j = std::size_t(of) + 1; j < rig.joints.size(); ++j)
      below[j] = rig.joints[j].parent >= 0 && below[std::size_t(rig.joints[j].parent)];
    for (VertexWeights& vw : vertices) {
      double a = 0, b = 0;
      for (int k = 0; k < vw.count; ++k) {
        const std::size_t j = vw.joint[std::size_t(k)];
        if (int(j) == parent) a += vw.weight[std::size_t(k)];
        else if (below[j]) b += vw.weight[std::size_t(k)];
      }
      const double t = std::min(a, b);
      if (!(t > 0)) continue;
      const double kept = (b - t) / b, handed = std::min(1.0, a / (a + b) / kHandOverShare);
      double onto = 0, own = 0;
      for (int k = 0; k < vw.count; ++k) {
        const std::size_t j = vw.joint[std::size_t(k)];
        if (int(j) == of) own += vw.weight[std::size_t(k)] * kept;
        else if (below[j]) onto += vw.weight[std::size_t(k)] * kept * handed;
      }
      Candidates c;
      c.offer(2 * t, int(h));
      if (own + onto > 0) c.offer(own + onto, of);
      for (int k = 0; k < vw.count; ++k) {
        const std::size_t j = vw.joint[std::size_t(k)];
        const double w = vw.weight[std::size_t(k)];
        if (int(j) == of) continue;
        c.offer(int(j) == parent ? w - t : below[j] ? w * kept * (1 - handed) : w, int(j));
      }
      vw = finish(c, int(h));
    }
  }
}

}  // namespace

SkinWeights subdivideWeights(const QuadMesh& parent, const SkinWeights& weights) {
  SkinWeights out;
  if (!weights.ok() || weights.vertices.size() != parent.positions.size()) {
    out.error = weights.ok() ? "the weights are not the mesh's" : weights.error;
    return out;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(parent.quads.size() * 4);
  for (const auto& q : parent.quads)
    for (std::size_t k = 0; k < 4; ++k) edges.push_back(std::minmax(q[k], q[(k + 1) % 4]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  out.vertices = weights.vertices;
  out.vertices.reserve(parent.positions.size() + edges.size() + parent.quads.size());
  const std::vector<VertexWeights>& w = weights.vertices;
  for (const auto& [a, b] : edges) out.vertices.push_back(blend({&w[a], &w[b]}));
  for (const auto& q : parent.quads) out.vertices.push_back(blend({&w[q[0]], &w[q[1]], &w[q[2]], &w[q[3]]}));
  return out;
}

SkinWeights smoothSkinWeights(const Rig& rig, const MergedSurface& cage, int levels) {
  SkinWeights w = computeSkinWeights(rig, cage);
  QuadMesh mesh = cage.mesh;
  for (int level = 0; level < levels && w.ok(); ++level) {
    w = subdivideWeights(mesh, w);
    SubdivideStats st;
    mesh = subdivideCatmullClark(mesh, 1, nullptr, &st);
    if (st.levels != 1 || mesh.positions.size() != w.vertices.size()) w.error = "the skin cannot be smoothed: " + st.problem;
  }
  return w;
}

std::vector<std::uint32_t> vertexSlots(const MergedSurface& surface, std::string* error) {
  std::vector<std::uint32_t> slots(surface.mesh.positions.size(), 0);
  for (const MergedGroup& g : surface.groups) {
    const std::optional<Slot> s = partSlotFromName(g.name);
    if (!s) {
      if (error) *error = "skin group '" + g.name + "' is not a slot";
      return {};
    }
    for (std::uint32_t q = g.firstQuad; q < g.firstQuad + g.quadCount && q < surface.mesh.quads.size(); ++q)
      for (std::uint32_t v : surface.mesh.quads[q])
        if (v < slots.size()) slots[v] |= bit(*s);
  }
  return slots;
}

SkinWeights computeSkinWeights(const Rig& rig, const MergedSurface& surface) {
  SkinWeights out;
  const QuadMesh& mesh = surface.mesh;
  if (!rig.ok() || rig.joints.empty()) out.error = rig.ok() ? "the rig has no joints" : rig.error;
  else if (mesh.positions.empty()) out.error = "the skin is empty";
  else if (rig.joints.size() > 65535) out.error = "the rig has more than 65535 joints";
  for (const auto& q : mesh.quads)
    for (std::uint32_t v : q)
      if (out.error.empty() && v >= mesh.positions.size()) out.error = "a skin quad uses a vertex out of range";
  const std::vector<std::uint32_t> slots = out.error.empty() ? vertexSlots(surface, &out.error) : std::vector<std::uint32_t>{};
  if (!out.error.empty()) return out;

  const Source src = sources(rig, mesh, slots);
  const System sys = heatSystem(mesh, src);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(sys.matrix);
  if (solver.info() != Eigen::Success) {
    out.error = "the heat system could not be factorised (a degenerate skin)";
    return out;
  }
  const std::size_t n = mesh.positions.size();
  std::vector<Candidates> cand(n);
  std::vector<char> isSource(rig.joints.size(), 0);
  for (int j : src.joint) isSource[std::size_t(j)] = 1;
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
  std::array<std::vector<double>, kPartSlotCount> factor;
  const Adjacency next = adjacency(mesh);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    if (!isSource[j]) continue;  // a joint that is no vertex's source gets no heat at all
    for (std::size_t v = 0; v < n; ++v) rhs[Eigen::Index(v)] = src.joint[v] == int(j) ? sys.heat[v] : 0.0;
    const Eigen::VectorXd w = solver.solve(rhs);
    const Slot s = rig.joints[j].slot;
    std::vector<double>& f = factor[std::size_t(s)];
    if (f.empty()) f = reachFactor(mesh, next, slots, s, fadeOf(s, slots, src));
    for (std::size_t v = 0; v < n; ++v) {
      const double wv = w[Eigen::Index(v)] * (slots[v] == 0 ? 1.0 : f[v]);
      if (wv > kNegligibleHeat) cand[v].offer(wv, int(j));
    }
  }
  out.vertices.resize(n);
  for (std::size_t v = 0; v < n; ++v) out.vertices[v] = finish(cand[v], src.joint[v]);
  shareWithHelpers(rig, out.vertices);
  return out;
}

}  // namespace bm
