// Holes, sockets and extrusions of the quad kit (contracts in quad_kit.h).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"
#include "engine/quad/quad_kit_detail.h"

namespace bm::quad {

namespace {

// Vertices on an edge that only one quad uses.
std::vector<std::uint32_t> openBoundaryVertices(const QuadMesh& mesh) {
  std::unordered_map<std::uint64_t, int> count;
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = std::min(q[i], q[(i + 1) % 4]), b = std::max(q[i], q[(i + 1) % 4]);
      ++count[(static_cast<std::uint64_t>(a) << 32) | b];
    }
  std::vector<std::uint32_t> out;
  for (const auto& [key, c] : count)
    if (c == 1) {
      out.push_back(static_cast<std::uint32_t>(key >> 32));
      out.push_back(static_cast<std::uint32_t>(key & 0xffffffffu));
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

VertexLoop cutHole(QuadMesh& mesh, const std::vector<std::uint32_t>& faces) {
  std::vector<std::uint32_t> sorted(faces);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted.empty()) return {};
  VertexLoop loop = detail::patchBoundary(mesh, sorted, /*requireInterior=*/true);
  if (loop.empty()) return {};
  // The patch ran its boundary one way; the faces that remain run it the other.
  std::reverse(loop.begin(), loop.end());
  std::size_t w = 0, next = 0;
  for (std::size_t f = 0; f < mesh.quads.size(); ++f) {
    if (next < sorted.size() && sorted[next] == f) {
      ++next;
      continue;
    }
    mesh.quads[w++] = mesh.quads[f];
  }
  mesh.quads.resize(w);
  ++mesh.version;
  return loop;
}

VertexLoop cutTubeHole(QuadMesh& mesh, const Tube& tube, int firstRing, int ringSpans,
                       int firstColumn, int columnSpans) {
  const auto faces = tubeFaces(mesh, tube, firstRing, ringSpans, firstColumn, columnSpans);
  if (faces.size() != static_cast<std::size_t>(ringSpans * columnSpans)) return {};
  return cutHole(mesh, faces);
}

VertexLoop cutCapHole(QuadMesh& mesh, const Cap& cap, int i0, int j0, int a, int b) {
  const auto faces = capFaces(mesh, cap, i0, j0, a, b);
  if (faces.size() != static_cast<std::size_t>(a * b)) return {};
  return cutHole(mesh, faces);
}

void orderLikeRing(const QuadMesh& mesh, VertexLoop& loop, const RingFrame& frame,
                   const CrossSection& section) {
  const std::size_t K = loop.size();
  if (K < 3) return;
  const RingBasis basis = ringBasis(frame);
  // Winding in the (side, up) plane around the loop's own centroid: the ring convention runs
  // from up towards side, i.e. with increasing atan2(side, up).
  const glm::vec3 c = loopCentroid(mesh, loop);
  double turn = 0.0;
  auto angle = [&](std::uint32_t v) {
    const glm::vec3 d = mesh.positions[v] - c;
    return std::atan2(static_cast<double>(glm::dot(d, basis.side)),
                      static_cast<double>(glm::dot(d, basis.up)));
  };
  for (std::size_t k = 0; k < K; ++k) {
    double d = angle(loop[(k + 1) % K]) - angle(loop[k]);
    while (d > 3.14159265358979323846) d -= 2 * 3.14159265358979323846;
    while (d < -3.14159265358979323846) d += 2 * 3.14159265358979323846;
    turn += d;
  }
  if (turn < 0.0) std::reverse(loop.begin(), loop.end());
  std::vector<glm::vec3> target;
  for (std::size_t k = 0; k < K; ++k)
    target.push_back(ringPoint(frame, section, static_cast<int>(K), static_cast<int>(k)));
  std::size_t best = 0;
  double bestCost = 1e300;
  for (std::size_t shift = 0; shift < K; ++shift) {
    double cost = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      const glm::vec3 d = mesh.positions[loop[(k + shift) % K]] - target[k];
      cost += glm::dot(d, d);
    }
    if (cost < bestCost - 1e-12) {
      bestCost = cost;
      best = shift;
    }
  }
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(best), loop.end());
}

SocketStats shapeSocket(QuadMesh& mesh, VertexLoop& loop, const SocketOptions& options) {
  SocketStats stats;
  const std::size_t K = loop.size();
  if (K < 4 || K % 4 != 0) return stats;
  orderLikeRing(mesh, loop, options.frame, options.section);

  const auto nb = detail::edgeNeighbours(mesh);
  std::unordered_map<std::uint32_t, glm::vec3> fixedMove;  // loop vertex -> its displacement
  for (std::size_t k = 0; k < K; ++k) {
    const glm::vec3 target =
        ringPoint(options.frame, options.section, static_cast<int>(K), static_cast<int>(k));
    const glm::vec3 d = target - mesh.positions[loop[k]];
    stats.maxLoopMove = std::max(stats.maxLoopMove, glm::length(d));
    fixedMove[loop[k]] = d;
  }
  // Other borders must stay put: they are already shaped to pair with a neighbour.
  std::unordered_set<std::uint32_t> pinned(options.locked.begin(), options.locked.end());
  for (std::uint32_t v : openBoundaryVertices(mesh)) pinned.insert(v);
  for (std::uint32_t v : loop) pinned.erase(v);
  std::vector<std::uint32_t> region;
  for (std::uint32_t v : vertexNeighbourhood(mesh, loop, options.relaxHops))
    if (!pinned.count(v)) region.push_back(v);
  // Harmonic share of the loop's move: Jacobi iterations of the graph Laplacian on the region,
  // the loop held at its move and everything beyond the region at zero. The region keeps its
  // own shape detail, it is only carried along.
  std::unordered_map<std::uint32_t, std::size_t> slot;
  for (std::size_t i = 0; i < region.size(); ++i) slot[region[i]] = i;
  std::vector<glm::vec3> move(region.size(), glm::vec3(0.0f));
  for (int it = 0; it < options.relaxIterations; ++it) {
    std::vector<glm::vec3> next(region.size());
    for (std::size_t i = 0; i < region.size(); ++i) {
      glm::vec3 sum(0.0f);
      for (std::uint32_t w : nb[region[i]]) {
        if (auto f = fixedMove.find(w); f != fixedMove.end())
          sum += f->second;
        else if (auto s = slot.find(w); s != slot.end())
          sum += move[s->second];
      }
      next[i] = nb[region[i]].empty() ? glm::vec3(0.0f)
                                      : sum / static_cast<float>(nb[region[i]].size());
    }
    move.swap(next);
  }
  for (const auto& [v, d] : fixedMove) mesh.positions[v] += d;
  for (std::size_t i = 0; i < region.size(); ++i) mesh.positions[region[i]] += move[i];
  // Exact ring positions (the additions above can round).
  placeRing(mesh, loop, options.frame, options.section);
  if (options.smoothIterations > 0) {
    RelaxOptions ro;
    ro.iterations = options.smoothIterations;
    ro.weight = 0.5f;
    ro.tangentialOnly = true;  // evens the quads without shrinking the body
    relaxVertices(mesh, region, ro);
  }
  for (std::size_t i = 0; i < region.size(); ++i)
    stats.maxRelaxMove = std::max(stats.maxRelaxMove, glm::length(move[i]));
  stats.relaxedVertices = static_cast<int>(region.size());
  ++mesh.version;
  return stats;
}

ExtrudeResult extrudePatch(QuadMesh& mesh, const std::vector<std::uint32_t>& faces,
                           const ExtrudeOptions& options) {
  ExtrudeResult result;
  std::vector<std::uint32_t> patch(faces);
  std::sort(patch.begin(), patch.end());
  patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
  if (patch.empty()) return result;
  const VertexLoop rim = detail::patchBoundary(mesh, patch, /*requireInterior=*/false);
  if (rim.empty()) return result;

  std::vector<std::uint32_t> verts;
  glm::vec3 normal(0.0f);
  for (std::uint32_t f : patch) {
    const auto& q = mesh.quads[f];
    verts.insert(verts.end(), q.begin(), q.end());
    const glm::vec3& a = mesh.positions[q[0]];
    normal += glm::cross(mesh.positions[q[1]] - a, mesh.positions[q[2]] - a) +
              glm::cross(mesh.positions[q[2]] - a, mesh.positions[q[3]] - a);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  glm::vec3 centroid(0.0f);
  for (std::uint32_t v : verts) centroid += mesh.positions[v];
  centroid /= static_cast<float>(verts.size());
  glm::vec3 dir = options.direction;
  if (glm::length(dir) <= 0.0f) dir = normal;
  if (glm::length(dir) <= 0.0f) return result;
  dir = glm::normalize(dir);
  auto lift = [&](const glm::vec3& p) {
    return centroid + (p - centroid) * options.scale + dir * options.distance + options.shift;
  };

  std::unordered_map<std::uint32_t, std::uint32_t> copy;  // rim vertex -> its lifted copy
  for (std::uint32_t v : rim) {
    const auto c = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(lift(mesh.positions[v]));
    copy[v] = c;
    result.newVertices.push_back(c);
  }
  const std::unordered_set<std::uint32_t> onRim(rim.begin(), rim.end());
  for (std::uint32_t v : verts)
    if (!onRim.count(v)) mesh.positions[v] = lift(mesh.positions[v]);
  for (std::uint32_t f : patch)
    for (auto& v : mesh.quads[f])
      if (auto it = copy.find(v); it != copy.end()) v = it->second;
  // The patch ran rim edge a -> b, so the surrounding face runs b -> a; the wall runs a -> b
  // at its foot and b' -> a' at its top, against the lifted patch.
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const std::uint32_t a = rim[k], b = rim[(k + 1) % rim.size()];
    result.sideQuads.push_back(static_cast<std::uint32_t>(mesh.quads.size()));
    mesh.quads.push_back({a, b, copy[b], copy[a]});
  }
  ++mesh.version;
  return result;
}

}  // namespace bm::quad
