// Seam smoothing with volume restore (contract in smooth.h).
#include "engine/skin/smooth.h"

#include <algorithm>
#include <chrono>
#include <cmath>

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

// The two-ring neighbourhood of c reaching across the seam (smooth.h, step 1).
void gatherNeighbourhood(const Joined& j, std::uint32_t c, std::vector<std::uint32_t>& out) {
  std::vector<std::uint32_t> frontier{c};
  if (j.partner[c] != kNone) frontier.push_back(j.partner[c]);
  std::vector<std::uint32_t> seen(frontier);
  for (int step = 0; step < 2; ++step) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t f : frontier)
      j.forEdgeNeighbour(f, [&](std::uint32_t n) {
        next.push_back(n);
        if (j.partner[n] != kNone) next.push_back(j.partner[n]);
      });
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    std::vector<std::uint32_t> fresh;
    std::sort(seen.begin(), seen.end());
    std::set_difference(next.begin(), next.end(), seen.begin(), seen.end(), std::back_inserter(fresh));
    seen.insert(seen.end(), fresh.begin(), fresh.end());
    frontier = std::move(fresh);
  }
  out.clear();
  for (std::uint32_t s : seen)
    if (s != c && s != j.partner[c]) out.push_back(s);
  std::sort(out.begin(), out.end());
}

}  // namespace

SmoothStats smoothSeam(QuadMesh& outSkin, QuadMesh& inSkin, const SeamPairing& pairing,
                       const std::vector<std::uint32_t>& outLocked,
                       const std::vector<std::uint32_t>& inLocked, const SmoothOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothStats stats;
  const std::uint32_t nOut = static_cast<std::uint32_t>(outSkin.positions.size());
  const std::uint32_t nIn = static_cast<std::uint32_t>(inSkin.positions.size());
  if (!pairing.ok()) stats.error = "no seam pairing" + (pairing.error.empty() ? std::string() : ": " + pairing.error);
  for (const SeamPair& pr : pairing.pairs)
    if (pr.out >= nOut || pr.in >= nIn) stats.error = "a seam pair refers to a vertex out of range";
  for (std::uint32_t v : outLocked)
    if (v >= nOut) stats.error = "an out locked vertex is out of range";
  for (std::uint32_t v : inLocked)
    if (v >= nIn) stats.error = "an in locked vertex is out of range";
  if (!stats.error.empty()) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  if (options.measureVolume) {
    stats.volumeBefore = weldedVolume(outSkin, inSkin, pairing);
    stats.volumeMeasured = true;
  }

  Joined j;
  j.nOut = nOut;
  j.p = outSkin.positions;
  j.p.insert(j.p.end(), inSkin.positions.begin(), inSkin.positions.end());
  const std::uint32_t n = nOut + nIn;
  j.partner.assign(n, kNone);
  for (const SeamPair& pr : pairing.pairs) {
    j.partner[pr.out] = nOut + pr.in;
    j.partner[nOut + pr.in] = pr.out;
  }
  j.outAdj = skin::edgeAdjacency(outSkin);
  j.inAdj = skin::edgeAdjacency(inSkin);

  // Weights (step 2).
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
  for (std::uint32_t v : outLocked) w[v] = 0;
  for (std::uint32_t v : inLocked) w[nOut + v] = 0;
  // A vertex with no quad has no neighbours and nothing to smooth towards.
  for (std::uint32_t c = 0; c < n; ++c) {
    const bool isolated = c < nOut ? j.outAdj.size(c) == 0 : j.inAdj.size(c - nOut) == 0;
    if (isolated) w[c] = 0;
  }

  // Neighbourhoods of the vertices that move (step 1), in CSR form.
  std::vector<std::vector<std::uint32_t>> lists(n);
  forEachVertex(n, [&](std::uint32_t c) {
    if (w[c] > 0) gatherNeighbourhood(j, c, lists[c]);
  });
  skin::Adjacency ring;
  ring.offsets.assign(n + 1, 0);
  for (std::uint32_t c = 0; c < n; ++c) ring.offsets[c + 1] = ring.offsets[c] + static_cast<std::uint32_t>(lists[c].size());
  ring.items.resize(ring.offsets[n]);
  for (std::uint32_t c = 0; c < n; ++c) std::copy(lists[c].begin(), lists[c].end(), ring.items.begin() + ring.offsets[c]);
  lists.clear();
  lists.shrink_to_fit();

  // Smoothing (step 3).
  const std::vector<glm::vec3> original = j.p;
  std::vector<glm::vec3> next(j.p);
  for (int it = 0; it < options.iterations; ++it) {
    forEachVertex(n, [&](std::uint32_t c) {
      if (!(w[c] > 0) || ring.size(c) == 0) {
        next[c] = j.p[c];
        return;
      }
      glm::dvec3 s(0.0);
      for (auto k = ring.begin(c); k != ring.end(c); ++k) s += glm::dvec3(j.p[*k]);
      const glm::vec3 mean(s / static_cast<double>(ring.size(c)));
      glm::vec3 step = w[c] * (mean - j.p[c]);
      // A step longer than a fraction of the vertex's own edges crosses a thin part (a bent knee
      // of 12 vertices round): there the two-ring mean lies inside, and no ray finds the way back.
      if (options.maxStepFraction > 0) {
        float edge = 0;
        int edges = 0;
        j.forEdgeNeighbour(c, [&](std::uint32_t k) {
          edge += glm::length(j.p[k] - j.p[c]);
          ++edges;
        });
        const float limit = options.maxStepFraction * (edges ? edge / float(edges) : 0.0f);
        const float len = glm::length(step);
        if (edges && len > limit && len > 0) step *= limit / len;
      }
      next[c] = j.p[c] + step;
    });
    std::swap(j.p, next);
  }

  // Volume restore (step 4).
  for (int pass = 0; options.volumeRestore && options.iterations > 0 && pass < std::max(1, options.restorePasses); ++pass) {
    const TriMesh outTri = triangulate(outSkin), inTri = triangulate(inSkin);  // pre-smoothed
    std::string err;
    auto query = MeshQuery::build({{&outTri.positions, &outTri.triangles}, {&inTri.positions, &inTri.triangles}}, &err);
    if (!query) {
      stats.error = "volume restore: " + err;  // the smoothing itself is still applied
      break;
    } else {
      QuadMesh so = outSkin, si = inSkin;
      std::copy(j.p.begin(), j.p.begin() + nOut, so.positions.begin());
      std::copy(j.p.begin() + nOut, j.p.end(), si.positions.begin());
      std::vector<glm::vec3> normal = vertexNormals(so);
      const std::vector<glm::vec3> inNormal = vertexNormals(si);
      normal.insert(normal.end(), inNormal.begin(), inNormal.end());
      std::vector<glm::vec3> joinedNormal(normal);
      for (std::uint32_t c = 0; c < n; ++c)
        if (j.partner[c] != kNone) {
          const glm::vec3 s = normal[c] + normal[j.partner[c]];
          const float l = glm::length(s);
          joinedNormal[c] = l > 0 ? s / l : normal[c];
        }
      // Signed distances along each vertex's own normal. They are averaged as numbers, not as
      // vectors: around a thin tube the neighbours' normals point every way round, and averaging
      // the offset vectors cancelled them, so thin limbs lost a quarter of their volume.
      std::vector<float> offset(n, 0.0f);
      std::vector<std::uint8_t> valid(n, 0);
      std::vector<std::uint8_t> missed(n, 0);
      forEachVertex(n, [&](std::uint32_t c) {
        const float moved = glm::length(j.p[c] - original[c]);
        const glm::vec3 nrm = joinedNormal[c];
        if (!(w[c] > 0) || !(moved > 0) || !(glm::length(nrm) > 0.5f)) return;
        float edge = 0;
        int edges = 0;
        j.forEdgeNeighbour(c, [&](std::uint32_t k) {
          edge += glm::length(j.p[k] - j.p[c]);
          ++edges;
        });
        const float r = options.jitterRadius * (edges ? edge / edges : moved);
        const glm::vec3 helper = std::abs(nrm.x) < 0.7f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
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
          const RayHit f = query->intersect(o, nrm, 0, tFar);
          const RayHit b = query->intersect(o, -nrm, 0, tFar);
          if (!f.hit && !b.hit) continue;
          sum += (f.hit && (!b.hit || f.t <= b.t)) ? f.t : -b.t;
          ++hits;
        }
        if (hits == 0) {
          missed[c] = 1;
          return;
        }
        offset[c] = static_cast<float>(sum / hits);
        valid[c] = 1;
      });
      if (pass == 0)
        for (std::uint8_t m : missed) stats.restoreMisses += m;
      // Offsets averaged over the vertex and its neighbourhood. Not scaled by the weight: the
      // offset is measured from where the weighted smoothing left the vertex.
      forEachVertex(n, [&](std::uint32_t c) {
        next[c] = j.p[c];
        if (!(w[c] > 0) || !valid[c]) return;
        double s = offset[c];
        int count = 1;
        for (auto k = ring.begin(c); k != ring.end(c); ++k)
          if (valid[*k]) {
            s += offset[*k];
            ++count;
          }
        next[c] = j.p[c] + joinedNormal[c] * static_cast<float>(s / count);
      });
      std::swap(j.p, next);
    }
  }

  // Seam pairs made coincident (step 5).
  for (const SeamPair& pr : pairing.pairs) {
    const std::uint32_t a = pr.out, b = nOut + pr.in;
    stats.largestPairGap = std::max(stats.largestPairGap, glm::length(j.p[a] - j.p[b]));
    const glm::vec3 mean = 0.5f * (j.p[a] + j.p[b]);
    j.p[a] = mean;
    j.p[b] = mean;
  }

  double moveSum = 0;
  for (std::uint32_t c = 0; c < n; ++c) {
    const float m = glm::length(j.p[c] - original[c]);
    stats.maxMove = std::max(stats.maxMove, m);
    if (w[c] > 0) {
      moveSum += m;
      ++(c < nOut ? stats.outSmoothed : stats.inSmoothed);
    }
  }
  const int smoothed = stats.outSmoothed + stats.inSmoothed;
  stats.meanMove = smoothed ? static_cast<float>(moveSum / smoothed) : 0.0f;
  std::copy(j.p.begin(), j.p.begin() + nOut, outSkin.positions.begin());
  std::copy(j.p.begin() + nOut, j.p.end(), inSkin.positions.begin());
  ++outSkin.version;
  ++inSkin.version;
  if (options.measureVolume) stats.volumeAfter = weldedVolume(outSkin, inSkin, pairing);
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

}  // namespace bm
