// Extrusion and shortening of a border along the spine (contract in extrude.h).
#include "engine/skin/extrude.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/rules/spine_curve.h"
#include "engine/skin/skin_graph.h"

namespace bm {
namespace {

std::string checkBorder(const QuadMesh& skin, const std::vector<std::uint32_t>& border) {
  if (border.size() < 3) return "border has " + std::to_string(border.size()) + " vertices; expected at least 3";
  std::set<std::uint32_t> seen;
  for (std::uint32_t v : border) {
    if (v >= skin.positions.size()) return "border vertex " + std::to_string(v) + " is out of range";
    if (!seen.insert(v).second) return "border repeats vertex " + std::to_string(v);
  }
  return {};
}

// The turn from the out normal to the target direction (the thesis' signed angle about the
// cross product axis): 2 atan(y / (sqrt(x^2 + y^2) + x)) with x = v1.v2, y = a.(v1 x v2).
struct Turn {
  glm::vec3 axis{0, 1, 0};
  float angle = 0;
};
Turn turnBetween(const glm::vec3& v1, const glm::vec3& v2) {
  Turn t;
  glm::vec3 c = glm::cross(v1, v2);
  const float x = glm::dot(v1, v2);
  if (glm::length(c) < 1e-6f) {
    if (x > 0) return t;  // already aligned
    // Opposite: any axis perpendicular to v1 gives the half turn.
    c = glm::cross(v1, std::abs(v1.x) < 0.7f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
  }
  t.axis = glm::normalize(c);
  const float y = glm::dot(t.axis, glm::cross(v1, v2));
  const float h = std::sqrt(x * x + y * y) + x;
  t.angle = h > 1e-12f ? 2.0f * std::atan(y / h) : 3.14159265358979f;
  return t;
}

glm::vec3 rotate(const Turn& t, float share, const glm::vec3& v) {
  return glm::angleAxis(t.angle * share, t.axis) * v;
}

}  // namespace

ExtrudeStats extrudeBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const std::vector<glm::vec3>& curveIn, const ExtrudeOptions& options,
                           std::vector<std::vector<std::uint32_t>>* newRings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExtrudeStats stats;
  auto fail = [&](std::string e) {
    stats.error = std::move(e);
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  };
  if (std::string e = checkBorder(skin, border); !e.empty()) return fail(e);
  if (curveIn.size() < 2) return fail("extrusion curve has fewer than 2 points");
  const std::size_t K = border.size();
  const std::set<std::uint32_t> onBorder(border.begin(), border.end());

  // Which way the faces run each border edge (one face per edge on an open border).
  std::vector<int> runs(K, 0);  // +1: a face runs border[k] -> border[k+1]; -1: the reverse
  for (const auto& q : skin.quads)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = q[i], b = q[(i + 1) % 4];
      if (!onBorder.count(a) || !onBorder.count(b)) continue;
      for (std::size_t k = 0; k < K; ++k) {
        if (border[k] == a && border[(k + 1) % K] == b) runs[k] += 1;
        if (border[k] == b && border[(k + 1) % K] == a) runs[k] -= 1;
      }
    }
  for (std::size_t k = 0; k < K; ++k)
    if (runs[k] != runs[0] || (runs[k] != 1 && runs[k] != -1))
      return fail("border edge " + std::to_string(border[k]) + "-" + std::to_string(border[(k + 1) % K]) +
                  " is not an open edge run the same way as the others");
  const bool forward = runs[0] == 1;

  // Existing ring spacing: the border vertices' edges leading away from the border.
  const skin::Adjacency adj = skin::edgeAdjacency(skin);
  double spacing = 0;
  int spans = 0;
  for (std::uint32_t v : border)
    for (auto it = adj.begin(v); it != adj.end(v); ++it)
      if (!onBorder.count(*it)) {
        spacing += glm::length(skin.positions[*it] - skin.positions[v]);
        ++spans;
      }
  float seg = options.segmentLength > 0 ? options.segmentLength : (spans ? static_cast<float>(spacing / spans) : 0.0f);
  if (!(seg > 0)) return fail("cannot tell the ring spacing at the border (no edges lead away from it)");

  const skin::LoopFrame outFrame = skin::loopFrame(skin, border, skin::meshCentroid(skin));
  if (!(glm::length(outFrame.normal) > 0.5f)) return fail("the out border is degenerate (no normal)");
  const float inLen = glm::length(options.inNormal);
  if (!(inLen > 0)) return fail("in border normal is zero");

  // The curve translated to start at the out border's centre, with its arc-length table.
  std::vector<glm::vec3> curve(curveIn);
  const glm::vec3 shift = outFrame.centre - curve.front();
  for (auto& p : curve) p += shift;
  std::vector<float> arc(curve.size(), 0.0f);
  for (std::size_t i = 1; i < curve.size(); ++i) arc[i] = arc[i - 1] + glm::length(curve[i] - curve[i - 1]);
  // Arc length of the curve point closest to the in centre.
  float L = 0, bestD = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
    const glm::vec3 a = curve[i], d = curve[i + 1] - a;
    const float dd = glm::dot(d, d);
    const float t = dd > 0 ? std::clamp(glm::dot(options.inCentre - a, d) / dd, 0.0f, 1.0f) : 0.0f;
    const float dist = glm::length(a + t * d - options.inCentre);
    if (dist < bestD) {
      bestD = dist;
      L = arc[i] + t * (arc[i + 1] - arc[i]);
    }
  }
  auto pointAt = [&](float s) {
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    std::size_t i = it == arc.begin() ? 0 : static_cast<std::size_t>(it - arc.begin()) - 1;
    i = std::min(i, curve.size() - 2);
    const float span = arc[i + 1] - arc[i];
    const float t = span > 0 ? std::clamp((s - arc[i]) / span, 0.0f, 1.0f) : 0.0f;
    return glm::mix(curve[i], curve[i + 1], t);
  };
  const int N = std::min(options.maxSegments, static_cast<int>(std::lround(L / seg)));
  stats.length = L;
  if (N < 1) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;  // shorter than half a segment: nothing to extrude
  }
  const glm::vec3 endOffset = options.inCentre - pointAt(L);
  const Turn turn = turnBetween(outFrame.normal, -options.inNormal / inLen);
  stats.segmentLength = L / static_cast<float>(N);
  stats.turnAngle = turn.angle;
  stats.endOffset = glm::length(endOffset);

  // The border's shape about its centre; ring i is that shape turned by i/N and placed.
  std::vector<glm::vec3> shape(K);
  for (std::size_t k = 0; k < K; ++k) shape[k] = skin.positions[border[k]] - outFrame.centre;
  auto place = [&](int i, std::size_t k) {
    const float share = static_cast<float>(i) / static_cast<float>(N);
    return pointAt(stats.segmentLength * static_cast<float>(i)) + share * endOffset + rotate(turn, share, shape[k]);
  };

  // New rings 0 .. N-1 (ring 0 where the border was), then the border at ring N.
  std::vector<std::vector<std::uint32_t>> rings(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) {
    rings[static_cast<std::size_t>(i)].resize(K);
    for (std::size_t k = 0; k < K; ++k) {
      rings[static_cast<std::size_t>(i)][k] = static_cast<std::uint32_t>(skin.positions.size());
      skin.positions.push_back(place(i, k));
    }
  }
  // Re-wire the faces behind the border to ring 0.
  std::vector<std::uint32_t> toRing0(skin.positions.size(), 0xffffffffu);
  for (std::size_t k = 0; k < K; ++k) toRing0[border[k]] = rings[0][k];
  for (auto& q : skin.quads)
    for (auto& v : q)
      if (toRing0[v] != 0xffffffffu) v = toRing0[v];
  for (std::size_t k = 0; k < K; ++k) skin.positions[border[k]] = place(N, k);
  for (int i = 0; i < N; ++i) {
    const auto& A = rings[static_cast<std::size_t>(i)];
    const auto& B = i + 1 < N ? rings[static_cast<std::size_t>(i + 1)] : border;
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t k1 = (k + 1) % K;
      if (forward)
        skin.quads.push_back({A[k1], A[k], B[k], B[k1]});
      else
        skin.quads.push_back({A[k], A[k1], B[k1], B[k]});
    }
  }
  ++skin.version;
  stats.ringsAdded = N;
  if (newRings) *newRings = std::move(rings);
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

ExtrudeStats extrudeBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const SpineCurve& curve, float fromArc, const ExtrudeOptions& options,
                           std::vector<std::vector<std::uint32_t>>* newRings) {
  // Sample finely enough that the polyline's arc length matches the curve's to well under a
  // percent for the bends a spine makes.
  const float total = curve.length();
  const float span = std::max(0.0f, total - fromArc);
  const int samples = std::clamp(static_cast<int>(std::ceil(span / std::max(1e-4f, total / 256.0f))), 2, 4096);
  std::vector<glm::vec3> poly;
  poly.reserve(static_cast<std::size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) poly.push_back(curve.pointAt(fromArc + span * static_cast<float>(i) / samples));
  return extrudeBorder(skin, border, poly, options, newRings);
}

ShortenStats shortenBorder(QuadMesh& skin, const std::vector<std::uint32_t>& border,
                           const ShortenOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ShortenStats stats;
  if (std::string e = checkBorder(skin, border); !e.empty()) {
    stats.error = e;
    return stats;
  }
  const skin::LoopFrame outFrame = skin::loopFrame(skin, border, skin::meshCentroid(skin));
  const float inLen = glm::length(options.inNormal);
  if (!(glm::length(outFrame.normal) > 0.5f) || !(inLen > 0)) {
    stats.error = "degenerate border normal";
    return stats;
  }
  const glm::vec3 move = options.inCentre - outFrame.centre;
  const Turn turn = turnBetween(outFrame.normal, -options.inNormal / inLen);
  stats.distance = glm::length(move);
  stats.region = std::max(options.region, 3.0f * stats.distance);
  if (!(stats.region > 0)) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  // The region: vertices reachable from the border through vertices within `region` behind it,
  // so skin elsewhere that happens to lie at the same depth (a leg under the belly) stays put.
  const skin::Adjacency adj = skin::edgeAdjacency(skin);
  auto depth = [&](std::uint32_t v) { return glm::dot(skin.positions[v] - outFrame.centre, outFrame.normal); };
  std::vector<std::uint8_t> inRegion(skin.positions.size(), 0), onBorder(skin.positions.size(), 0);
  for (std::uint32_t v : border) onBorder[v] = 1;
  std::vector<std::uint32_t> stack(border.begin(), border.end());
  for (std::uint32_t v : border) inRegion[v] = 1;
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (auto it = adj.begin(v); it != adj.end(v); ++it)
      if (!inRegion[*it] && depth(*it) > -stats.region) {
        inRegion[*it] = 1;
        stack.push_back(*it);
      }
  }
  std::vector<glm::vec3> next(skin.positions);
  for (std::uint32_t v = 0; v < skin.positions.size(); ++v) {
    if (!inRegion[v]) continue;
    const float t = std::clamp(1.0f + depth(v) / stats.region, 0.0f, 1.0f);
    const float g = onBorder[v] ? 1.0f : t * t * (3.0f - 2.0f * t);  // the border lands exactly
    if (!(g > 0)) continue;
    next[v] = outFrame.centre + g * move + rotate(turn, g, skin.positions[v] - outFrame.centre);
    ++stats.verticesMoved;
  }
  skin.positions = std::move(next);
  ++skin.version;
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

}  // namespace bm
