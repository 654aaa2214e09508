// Seam smoothing with volume restore (contract in smooth.h).
#include "engine/skin/smooth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/mesh_checks.h"
#include "engine/query/mesh_query.h"
#include "engine/skin/merge.h"
#include "engine/skin/skin_graph.h"

namespace bm {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

template <class F>
void forEachVertex(std::size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) f(static_cast<std::uint32_t>(i));
  });
}

double weldedVolume(const QuadMesh& out, const QuadMesh& in, const SeamPairing& pairing) {
  std::vector<Weld> welds;
  appendWelds(welds, 0, 1, pairing.pairs);
  const MergedSurface m = mergeParts({{"out", &out}, {"in", &in}}, welds);
  if (!m.ok()) return 0;
  return enclosedVolume(m.mesh, boundaryLoops(m.mesh));
}

// The two skins as one index space: out vertices first, then in vertices.
struct Joined {
  std::uint32_t nOut = 0;
  std::vector<glm::vec3> p;
  std::vector<glm::vec3> base;  // smoothing acts on p - base; all zero when smoothing positions
  float restoreShare = 1;       // of the volume restore's offsets applied: the share of positions smoothed
  std::vector<std::uint32_t> partner;  // across the seam, or kNone
  skin::Adjacency outAdj, inAdj;
  template <class F>
  void forEdgeNeighbour(std::uint32_t c, F&& f) const {
    if (c < nOut) {
      for (auto it = outAdj.begin(c); it != outAdj.end(c); ++it) f(*it);
    } else {
      const std::uint32_t v = c - nOut;
      for (auto it = inAdj.begin(v); it != inAdj.end(v); ++it) f(*it + nOut);
    }
  }
};

// Scratch for gatherNeighbourhood, one per block of vertices: `stamp[v] == c + 1` marks v as
// gathered for c (each c is gathered once per block, so no clearing is needed).
struct GatherScratch {
  std::vector<std::uint32_t> stamp, frontier, next;
  explicit GatherScratch(std::size_t n) : stamp(n, 0) {}
};

// The two-ring neighbourhood of c reaching across the seam (smooth.h, step 1), sorted.
void gatherNeighbourhood(const Joined& j, std::uint32_t c, GatherScratch& g, std::vector<std::uint32_t>& out) {
  const std::uint32_t id = c + 1;
  out.clear();
  g.frontier.clear();
  auto visit = [&](std::uint32_t v, bool keep) {
    if (g.stamp[v] == id) return;
    g.stamp[v] = id;
    g.next.push_back(v);
    if (keep) out.push_back(v);
  };
  g.next.clear();
  visit(c, false);
  if (j.partner[c] != kNone) visit(j.partner[c], false);
  for (int step = 0; step < 2; ++step) {
    std::swap(g.frontier, g.next);
    g.next.clear();
    for (std::uint32_t f : g.frontier)
      j.forEdgeNeighbour(f, [&](std::uint32_t n) {
        visit(n, true);
        if (j.partner[n] != kNone) visit(j.partner[n], true);
      });
  }
  std::sort(out.begin(), out.end());
}

// The triangles of `t` with a vertex marked in `near` (t's vertex v is near[offset + v]). A ray of
// the volume restore runs at most three steps of a vertex that moved, under an edge's length,
// so the surface two rings round the moving vertices is all it can meet; the rest of the part
// need not be in the ray query.
TriMesh nearTriangles(TriMesh t, const std::vector<std::uint8_t>& near, std::uint32_t offset) {
  std::size_t kept = 0;
  for (const auto& tri : t.triangles)
    if (near[offset + tri[0]] || near[offset + tri[1]] || near[offset + tri[2]]) t.triangles[kept++] = tri;
  t.triangles.resize(kept);
  return t;
}

std::string checkInput(std::uint32_t nOut, std::uint32_t nIn, const SeamPairing& pairing,
                       const std::vector<std::uint32_t>& outLocked, const std::vector<std::uint32_t>& inLocked) {
  if (!pairing.ok()) return "no seam pairing" + (pairing.error.empty() ? std::string() : ": " + pairing.error);
  for (const SeamPair& pr : pairing.pairs)
    if (pr.out >= nOut || pr.in >= nIn) return "a seam pair refers to a vertex out of range";
  for (std::uint32_t v : outLocked)
    if (v >= nOut) return "an out locked vertex is out of range";
  for (std::uint32_t v : inLocked)
    if (v >= nIn) return "an in locked vertex is out of range";
  return {};
}

// With `outReference`, base = keep x reference (smooth.h, "Blending the snap").
Joined joinSkins(const QuadMesh& outSkin, const QuadMesh& inSkin, const SeamPairing& pairing,
                 const std::vector<glm::vec3>* outReference, float keep) {
  Joined j;
  j.nOut = static_cast<std::uint32_t>(outSkin.positions.size());
  j.p = outSkin.positions;
  j.p.insert(j.p.end(), inSkin.positions.begin(), inSkin.positions.end());
  j.base.assign(j.p.size(), glm::vec3(0));
  if (outReference) {
    keep = std::clamp(keep, 0.0f, 1.0f);
    std::transform(outReference->begin(), outReference->end(), j.base.begin(), [&](const glm::vec3& r) { return keep * r; });
    std::transform(inSkin.positions.begin(), inSkin.positions.end(), j.base.begin() + j.nOut,
                   [&](const glm::vec3& r) { return keep * r; });
    j.restoreShare = 1.0f - keep;
  }
  j.partner.assign(j.p.size(), kNone);
  for (const SeamPair& pr : pairing.pairs) {
    j.partner[pr.out] = j.nOut + pr.in;
    j.partner[j.nOut + pr.in] = pr.out;
  }
  j.outAdj = skin::edgeAdjacency(outSkin);
  j.inAdj = skin::edgeAdjacency(inSkin);
  return j;
}

// The distance from p to the nearest of `points` (infinity for none).
float nearest(const glm::vec3& p, const std::vector<glm::vec3>& points) {
  float best = std::numeric_limits<float>::infinity();
  for (const glm::vec3& q : points) best = std::min(best, glm::distance(p, q));
  return best;
}

// Step 2's share: a vertex's weight is scaled by (o - s) / (o + s), s and o its
// distances to the nearest vertex of this seam and of the part's other borders, 0 where o <= s:
// for the in part only, the one that several connections smooth (a chest with a left and a
// right shoulder, a pair of wings, a neck). Its seams then smooth disjoint regions that fade out
// where they meet, so the result does not depend on which connection ran first and mirrored
// connections give mirrored skins.
void shareWithOtherBorders(const Joined& j, const SeamPairing& pairing, const std::vector<std::uint32_t>& inLocked,
                           std::vector<float>& w) {
  std::vector<glm::vec3> seam, other;
  for (const SeamPair& pr : pairing.pairs) seam.push_back(j.p[pr.out]);
  for (std::uint32_t v : inLocked) other.push_back(j.p[j.nOut + v]);
  if (other.empty()) return;
  forEachVertex(w.size() - j.nOut, [&](std::uint32_t i) {
    const std::uint32_t c = j.nOut + i;
    if (!(w[c] > 0)) return;
    const float s = nearest(j.p[c], seam), o = nearest(j.p[c], other);
    w[c] *= o > s ? (o - s) / (o + s) : 0.0f;
  });
}

// Step 2: each vertex's weight; sets stats.envelope.
std::vector<float> smoothingWeights(const Joined& j, const QuadMesh& inSkin, const SeamPairing& pairing,
                                    const std::vector<std::uint32_t>& outLocked,
                                    const std::vector<std::uint32_t>& inLocked, const SmoothOptions& options,
                                    SmoothStats& stats) {
  const std::uint32_t n = static_cast<std::uint32_t>(j.p.size()), nOut = j.nOut;
  glm::dvec3 centreSum(0.0);
  for (const SeamPair& pr : pairing.pairs) centreSum += glm::dvec3(inSkin.positions[pr.in]);
  const glm::vec3 centre(centreSum / static_cast<double>(pairing.pairs.size()));
  float e = options.envelope;
  if (!(e > 0)) {
    e = 0;
    for (const SeamPair& pr : pairing.pairs) e = std::max(e, glm::length(inSkin.positions[pr.in] - centre));
  }
  stats.envelope = e;
  std::vector<float> w(n, 0.0f);
  for (std::uint32_t c = 0; c < n; ++c) {
    if (c < nOut && !options.outFalloff) {
      w[c] = 1.0f;
      continue;
    }
    const float d = glm::length(j.p[c] - centre);
    w[c] = d <= e ? 1.0f : (d < 2 * e ? 1.0f - (d - e) / e : 0.0f);
  }
  shareWithOtherBorders(j, pairing, inLocked, w);
  for (std::uint32_t v : outLocked) w[v] = 0;
  for (std::uint32_t v : inLocked) w[nOut + v] = 0;
  // A vertex with no quad has no neighbours and nothing to smooth towards.
  for (std::uint32_t c = 0; c < n; ++c) {
    const bool isolated = c < nOut ? j.outAdj.size(c) == 0 : j.inAdj.size(c - nOut) == 0;
    if (isolated) w[c] = 0;
  }
  return w;
}

// Step 1 for the vertices that move, in CSR form.
skin::Adjacency neighbourhoods(const Joined& j, const std::vector<float>& w) {
  const std::size_t n = j.p.size();
  std::vector<std::vector<std::uint32_t>> lists(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    GatherScratch g(n);
    for (std::size_t c = r.begin(); c != r.end(); ++c)
      if (w[c] > 0) gatherNeighbourhood(j, static_cast<std::uint32_t>(c), g, lists[c]);
  });
  skin::Adjacency ring;
  ring.offsets.assign(n + 1, 0);
  for (std::size_t c = 0; c < n; ++c) ring.offsets[c + 1] = ring.offsets[c] + static_cast<std::uint32_t>(lists[c].size());
  ring.items.resize(ring.offsets[n]);
  for (std::size_t c = 0; c < n; ++c) std::copy(lists[c].begin(), lists[c].end(), ring.items.begin() + ring.offsets[c]);
  return ring;
}

float meanEdge(const Joined& j, std::uint32_t c, int* count = nullptr) {
  float edge = 0;
  int edges = 0;
  j.forEdgeNeighbour(c, [&](std::uint32_t k) {
    edge += glm::length(j.p[k] - j.p[c]);
    ++edges;
  });
  if (count) *count = edges;
  return edges ? edge / float(edges) : 0.0f;
}

// Step 3: Jacobi steps towards the neighbourhood means.
void smoothSteps(Joined& j, const std::vector<float>& w, const skin::Adjacency& ring, const SmoothOptions& options) {
  std::vector<glm::vec3> next(j.p);
  for (int it = 0; it < options.iterations; ++it) {
    forEachVertex(j.p.size(), [&](std::uint32_t c) {
      if (!(w[c] > 0) || ring.size(c) == 0) {
        next[c] = j.p[c];
        return;
      }
      glm::dvec3 s(0.0);
      for (auto k = ring.begin(c); k != ring.end(c); ++k) s += glm::dvec3(j.p[*k] - j.base[*k]);
      const glm::vec3 mean(s / static_cast<double>(ring.size(c)));
      glm::vec3 step = w[c] * (mean - (j.p[c] - j.base[c]));
      // A step longer than a fraction of the vertex's own edges crosses a thin part (a bent knee
      // of 12 vertices round): there the two-ring mean lies inside, and no ray finds the way back.
      if (options.maxStepFraction > 0) {
        int edges = 0;
        const float limit = options.maxStepFraction * meanEdge(j, c, &edges);
        const float len = glm::length(step);
        if (edges && len > limit && len > 0) step *= limit / len;
      }
      next[c] = j.p[c] + step;
    });
    std::swap(j.p, next);
  }
}

// Each vertex's normal on the smoothed skins, a seam vertex's shared with its partner.
std::vector<glm::vec3> joinedNormals(const Joined& j, const QuadMesh& outSkin, const QuadMesh& inSkin) {
  QuadMesh so = outSkin, si = inSkin;
  std::copy(j.p.begin(), j.p.begin() + j.nOut, so.positions.begin());
  std::copy(j.p.begin() + j.nOut, j.p.end(), si.positions.begin());
  std::vector<glm::vec3> normal = vertexNormals(so);
  const std::vector<glm::vec3> inNormal = vertexNormals(si);
  normal.insert(normal.end(), inNormal.begin(), inNormal.end());
  std::vector<glm::vec3> joined(normal);
  for (std::size_t c = 0; c < normal.size(); ++c)
    if (j.partner[c] != kNone) {
      const glm::vec3 s = normal[c] + normal[j.partner[c]];
      const float l = glm::length(s);
      joined[c] = l > 0 ? s / l : normal[c];
    }
  return joined;
}

// The signed distance along `nrm` from c back to the pre-smoothed surface: the mean over rays
// from c and `jitterRays` points round it, both ways. False when every ray missed.
bool restoreOffset(const Joined& j, std::uint32_t c, float moved, const glm::vec3& nrm, const MeshQuery& query,
                   const SmoothOptions& options, float& offset) {
  int edges = 0;
  const float edge = meanEdge(j, c, &edges);
  const float r = options.jitterRadius * (edges ? edge : moved);
  // The helper axis lies in the x = 0 plane and is chosen by |n.y|, so a vertex mirrored in that
  // plane (an animal's midplane) gets its rays mirrored too and the two sides restore alike.
  const glm::vec3 helper = std::abs(nrm.y) < 0.7f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 t1 = glm::normalize(glm::cross(nrm, helper)), t2 = glm::cross(nrm, t1);
  const float tFar = 3.0f * moved + 1e-6f;
  double sum = 0;
  int hits = 0;
  const int rays = std::max(0, options.jitterRays);
  for (int k = 0; k <= rays; ++k) {
    glm::vec3 o = j.p[c];
    if (k > 0) {
      const float a = 6.28318530718f * static_cast<float>(k - 1) / static_cast<float>(rays);
      o += r * (std::cos(a) * t1 + std::sin(a) * t2);
    }
    const RayHit f = query.intersect(o, nrm, 0, tFar);
    const RayHit b = query.intersect(o, -nrm, 0, tFar);
    if (!f.hit && !b.hit) continue;
    sum += (f.hit && (!b.hit || f.t <= b.t)) ? f.t : -b.t;
    ++hits;
  }
  if (hits == 0) return false;
  offset = static_cast<float>(sum / hits);
  return true;
}

// One pass of step 4; returns the vertices whose rays all missed.
int restorePass(Joined& j, const std::vector<glm::vec3>& original, const std::vector<float>& w,
                const skin::Adjacency& ring, const QuadMesh& outSkin, const QuadMesh& inSkin, const MeshQuery& query,
                const SmoothOptions& options) {
  const std::size_t n = j.p.size();
  const std::vector<glm::vec3> normal = joinedNormals(j, outSkin, inSkin);
  // Signed distances along each vertex's own normal. They are averaged as numbers, not as
  // vectors: around a thin tube the neighbours' normals point every way round, and averaging
  // the offset vectors cancelled them, so thin limbs lost a quarter of their volume.
  std::vector<float> offset(n, 0.0f);
  std::vector<std::uint8_t> valid(n, 0), missed(n, 0);
  forEachVertex(n, [&](std::uint32_t c) {
    const float moved = glm::length(j.p[c] - original[c]);
    if (!(w[c] > 0) || !(moved > 0) || !(glm::length(normal[c]) > 0.5f)) return;
    if (restoreOffset(j, c, moved, normal[c], query, options, offset[c])) valid[c] = 1;
    else missed[c] = 1;
  });
  // Offsets averaged over the vertex and its neighbourhood. Not scaled by the weight: the
  // offset is measured from where the weighted smoothing left the vertex.
  std::vector<glm::vec3> next(j.p);
  forEachVertex(n, [&](std::uint32_t c) {
    if (!(w[c] > 0) || !valid[c]) return;
    double s = offset[c];
    int count = 1;
    for (auto k = ring.begin(c); k != ring.end(c); ++k)
      if (valid[*k]) {
        s += offset[*k];
        ++count;
      }
    next[c] = j.p[c] + normal[c] * (j.restoreShare * static_cast<float>(s / count));
  });
  std::swap(j.p, next);
  int misses = 0;
  for (std::uint8_t m : missed) misses += m;
  return misses;
}

// Step 4: the passes against the pre-smoothed surface near the vertices that moved.
void restoreVolume(Joined& j, const std::vector<glm::vec3>& original, const std::vector<float>& w,
                   const skin::Adjacency& ring, const QuadMesh& outSkin, const QuadMesh& inSkin,
                   const SmoothOptions& options, SmoothStats& stats) {
  std::vector<std::uint8_t> near(j.p.size(), 0);
  for (std::size_t c = 0; c < j.p.size(); ++c)
    if (w[c] > 0) {
      near[c] = 1;
      for (auto k = ring.begin(c); k != ring.end(c); ++k) near[*k] = 1;
    }
  const TriMesh outTri = nearTriangles(triangulate(outSkin), near, 0);
  const TriMesh inTri = nearTriangles(triangulate(inSkin), near, j.nOut);
  std::string err;
  auto query = MeshQuery::build({{&outTri.positions, &outTri.triangles}, {&inTri.positions, &inTri.triangles}}, &err);
  if (!query) {
    stats.error = "volume restore: " + err;  // the smoothing itself is still applied
    return;
  }
  for (int pass = 0; pass < std::max(1, options.restorePasses); ++pass) {
    const int misses = restorePass(j, original, w, ring, outSkin, inSkin, *query, options);
    if (pass == 0) stats.restoreMisses = misses;
  }
}

// Step 5, then the statistics of the moves.
void closeSeam(Joined& j, const SeamPairing& pairing, const std::vector<glm::vec3>& original,
               const std::vector<float>& w, SmoothStats& stats) {
  for (const SeamPair& pr : pairing.pairs) {
    const std::uint32_t a = pr.out, b = j.nOut + pr.in;
    stats.largestPairGap = std::max(stats.largestPairGap, glm::length(j.p[a] - j.p[b]));
    const glm::vec3 mean = 0.5f * (j.p[a] + j.p[b]);
    j.p[a] = mean;
    j.p[b] = mean;
  }
  double moveSum = 0;
  for (std::uint32_t c = 0; c < j.p.size(); ++c) {
    const float m = glm::length(j.p[c] - original[c]);
    stats.maxMove = std::max(stats.maxMove, m);
    if (w[c] > 0) {
      moveSum += m;
      ++(c < j.nOut ? stats.outSmoothed : stats.inSmoothed);
    }
  }
  const int smoothed = stats.outSmoothed + stats.inSmoothed;
  stats.meanMove = smoothed ? static_cast<float>(moveSum / smoothed) : 0.0f;
}

}  // namespace

SmoothStats smoothSeam(QuadMesh& outSkin, QuadMesh& inSkin, const SeamPairing& pairing,
                       const std::vector<std::uint32_t>& outLocked,
                       const std::vector<std::uint32_t>& inLocked, const SmoothOptions& options,
                       const std::vector<glm::vec3>* outReference) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothStats stats;
  const std::uint32_t nOut = static_cast<std::uint32_t>(outSkin.positions.size());
  stats.error = checkInput(nOut, static_cast<std::uint32_t>(inSkin.positions.size()), pairing, outLocked, inLocked);
  if (stats.error.empty() && outReference && outReference->size() != nOut)
    stats.error = "the out reference has " + std::to_string(outReference->size()) + " positions, the out skin " +
                  std::to_string(nOut);
  if (!stats.error.empty()) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  if (options.measureVolume) {
    stats.volumeBefore = weldedVolume(outSkin, inSkin, pairing);
    stats.volumeMeasured = true;
  }
  Joined j = joinSkins(outSkin, inSkin, pairing, outReference, options.keepReference);
  const std::vector<float> w = smoothingWeights(j, inSkin, pairing, outLocked, inLocked, options, stats);
  const skin::Adjacency ring = neighbourhoods(j, w);
  const std::vector<glm::vec3> original = j.p;
  smoothSteps(j, w, ring, options);
  // Averaging displacements loses no volume: only the share of positions averaged is restored.
  if (options.volumeRestore && options.iterations > 0 && j.restoreShare > 0) restoreVolume(j, original, w, ring, outSkin, inSkin, options, stats);
  closeSeam(j, pairing, original, w, stats);
  std::copy(j.p.begin(), j.p.begin() + nOut, outSkin.positions.begin());
  std::copy(j.p.begin() + nOut, j.p.end(), inSkin.positions.begin());
  ++outSkin.version;
  ++inSkin.version;
  if (options.measureVolume) stats.volumeAfter = weldedVolume(outSkin, inSkin, pairing);
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

}  // namespace bm
