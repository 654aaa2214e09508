// Seam alignment (contract in seam.h).
#include "engine/skin/seam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include <glm/geometric.hpp>

#include "engine/skin/skin_graph.h"

namespace bm {
namespace {

std::string checkLoop(const QuadMesh& mesh, const std::vector<std::uint32_t>& loop, const char* which) {
  if (loop.size() < 3) return std::string(which) + " border has " + std::to_string(loop.size()) + " vertices; expected at least 3";
  std::set<std::uint32_t> seen;
  for (std::uint32_t v : loop) {
    if (v >= mesh.positions.size())
      return std::string(which) + " border vertex " + std::to_string(v) + " is out of range (skin has " +
             std::to_string(mesh.positions.size()) + " vertices)";
    if (!seen.insert(v).second) return std::string(which) + " border repeats vertex " + std::to_string(v);
  }
  return {};
}

// +1 when a face runs the directed edge a -> b, -1 when one runs b -> a, 0 when neither.
int faceDirection(const QuadMesh& mesh, std::uint32_t a, std::uint32_t b) {
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k) {
      if (q[k] == a && q[(k + 1) % 4] == b) return 1;
      if (q[k] == b && q[(k + 1) % 4] == a) return -1;
    }
  return 0;
}

glm::vec3 unitOrZero(const glm::vec3& v) {
  const float l = glm::length(v);
  return l > 0 ? v / l : glm::vec3(0.0f);
}

}  // namespace

SeamPairing pairBorders(const QuadMesh& outSkin, const std::vector<std::uint32_t>& outLoop,
                        const QuadMesh& inSkin, const std::vector<std::uint32_t>& inLoop,
                        const SeamOptions& options) {
  SeamPairing p;
  p.error = checkLoop(outSkin, outLoop, "out");
  if (p.error.empty()) p.error = checkLoop(inSkin, inLoop, "in");
  if (p.error.empty() && outLoop.size() != inLoop.size())
    p.error = "out border has " + std::to_string(outLoop.size()) + " vertices and in border " +
              std::to_string(inLoop.size()) + "; they must match to pair one to one";
  if (!p.error.empty()) return p;

  const std::size_t K = outLoop.size();
  auto outP = [&](std::size_t k) { return outSkin.positions[outLoop[k % K]]; };
  auto inP = [&](std::size_t k) { return inSkin.positions[inLoop[k % K]]; };

  // The closest pair; ties go to the lowest (out, in) positions for determinism.
  std::size_t so = 0, si = 0;
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t b = 0; b < K; ++b) {
      const glm::vec3 d = outP(a) - inP(b);
      const float dd = glm::dot(d, d);
      if (dd < best) {
        best = dd;
        so = a;
        si = b;
      }
    }

  // Direction: out walks forward from so; compare its first edge with both in edges from si.
  const glm::vec3 outDir = unitOrZero(outP(so + 1) - outP(so));
  const float fwd = glm::dot(outDir, unitOrZero(inP(si + 1) - inP(si)));
  const float back = glm::dot(outDir, unitOrZero(inP(si + K - 1) - inP(si)));
  auto total = [&](bool rev) {
    double s = 0;
    for (std::size_t j = 0; j < K; ++j) {
      const std::size_t ip = rev ? (si + K - j) % K : (si + j) % K;
      const glm::vec3 d = outP(so + j) - inP(ip);
      s += glm::dot(d, d);
    }
    return s;
  };
  bool rev = back > fwd;
  if (std::abs(back - fwd) <= options.directionTieTolerance) rev = total(true) < total(false);

  // Beyond the thesis: the direction is a matter of topology, not of geometry. Welding the two
  // parts gives a consistently oriented surface only when each paired edge is run one way by
  // the out part's faces and the other way by the in part's, so when both borders are open
  // boundaries that fixes the direction; the start is then the rotation with the least total
  // squared distance (more robust than the single closest pair when the borders are far apart
  // or turned). The thesis's rule stays for borders whose faces do not tell.
  const int fo = faceDirection(outSkin, outLoop[0], outLoop[1]);
  const int fi = faceDirection(inSkin, inLoop[0], inLoop[1]);
  if (fo != 0 && fi != 0) {
    rev = fo == fi;
    double bestTotal = std::numeric_limits<double>::infinity();
    for (std::size_t start = 0; start < K; ++start) {
      double s = 0;
      for (std::size_t j = 0; j < K; ++j) {
        const std::size_t ip = rev ? (start + K - j) % K : (start + j) % K;
        const glm::vec3 d = outP(j) - inP(ip);
        s += glm::dot(d, d);
      }
      if (s < bestTotal) {
        bestTotal = s;
        so = 0;
        si = start;
      }
    }
  }

  p.reversed = rev;
  p.inPosition.assign(K, 0);
  p.pairs.resize(K);
  for (std::size_t j = 0; j < K; ++j) {
    const std::size_t ko = (so + j) % K;
    const std::size_t ki = rev ? (si + K - j) % K : (si + j) % K;
    p.inPosition[ko] = static_cast<std::uint32_t>(ki);
  }
  for (std::size_t k = 0; k < K; ++k) p.pairs[k] = {outLoop[k], inLoop[p.inPosition[k]]};
  return p;
}

SeamStats alignSeam(QuadMesh& outSkin, const std::vector<std::uint32_t>& outLoop,
                    const QuadMesh& inSkin, const std::vector<std::uint32_t>& inLoop,
                    SeamPairing* pairing, const SeamOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SeamStats stats;
  SeamPairing p = pairBorders(outSkin, outLoop, inSkin, inLoop, options);
  if (!p.ok()) {
    stats.error = p.error;
  } else {
    double sum = 0;
    for (const SeamPair& pr : p.pairs) {
      const float gap = glm::length(outSkin.positions[pr.out] - inSkin.positions[pr.in]);
      stats.largestGap = std::max(stats.largestGap, gap);
      sum += gap;
      outSkin.positions[pr.out] = inSkin.positions[pr.in];
    }
    stats.meanGap = static_cast<float>(sum / static_cast<double>(p.pairs.size()));
    ++outSkin.version;
  }
  if (pairing) *pairing = std::move(p);
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

}  // namespace bm
