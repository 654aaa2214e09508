// Cutting a part's quads into discs for the UV unwrap (contract in uv_chart.h, method in
// uv_unwrap.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <queue>

#include <glm/geometric.hpp>

#include "engine/skin/uv_chart.h"

namespace bm::uv {
namespace {

// A seam on an edge whose faces turn to the viewer costs up to this many times more than one
// turned away (step 3), so seams run underneath and on the inner side where they can.
constexpr float kVisibleSeamCost = 2.0f;

// Every edge of the piece with the quads (local index) and the side (corner k: edge k -> k+1)
// that use it, sorted by edge.
struct EdgeUse {
  Edge edge;
  std::uint32_t quad;
  int side;
};
std::vector<EdgeUse> edgeUses(const QuadMesh& mesh, const std::vector<std::uint32_t>& quads) {
  std::vector<EdgeUse> uses;
  uses.reserve(quads.size() * 4);
  for (std::uint32_t i = 0; i < quads.size(); ++i) {
    const auto& q = mesh.quads[quads[i]];
    for (int k = 0; k < 4; ++k) uses.push_back({edgeOf(q[k], q[(k + 1) % 4]), i, k});
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.quad != b.quad ? a.quad < b.quad : a.side < b.side;
  });
  return uses;
}

// Calls f(first, count) for each run of uses of one edge.
template <class F>
void forEachEdge(const std::vector<EdgeUse>& uses, F f) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].edge == uses[i].edge) ++j;
    f(i, j - i);
    i = j;
  }
}

glm::vec3 quadCentroid(const QuadMesh& mesh, std::uint32_t q) {
  const auto& c = mesh.quads[q];
  return (mesh.positions[c[0]] + mesh.positions[c[1]] + mesh.positions[c[2]] + mesh.positions[c[3]]) * 0.25f;
}

glm::vec3 quadNormal(const QuadMesh& mesh, std::uint32_t q) {
  const auto& c = mesh.quads[q];
  const glm::vec3 n = glm::cross(mesh.positions[c[2]] - mesh.positions[c[0]], mesh.positions[c[3]] - mesh.positions[c[1]]);
  const float l = glm::length(n);
  return l > 0 ? n / l : glm::vec3(0.0f);
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

int cornerOf(const std::array<std::uint32_t, 4>& q, std::uint32_t v) {
  for (int k = 0; k < 4; ++k)
    if (q[k] == v) return k;
  return 0;
}

}  // namespace

std::vector<Piece> connectedPieces(const QuadMesh& mesh, const std::vector<std::uint32_t>& quads) {
  const std::vector<EdgeUse> uses = edgeUses(mesh, quads);
  UnionFind uf(quads.size());
  forEachEdge(uses, [&](std::size_t first, std::size_t count) {
    if (count == 2) uf.join(uses[first].quad, uses[first + 1].quad);
  });
  std::map<std::uint32_t, std::size_t> pieceOf;
  std::vector<Piece> pieces;
  for (std::uint32_t i = 0; i < quads.size(); ++i) {
    auto [it, fresh] = pieceOf.emplace(uf.find(i), pieces.size());
    if (fresh) pieces.emplace_back();
    pieces[it->second].quads.push_back(quads[i]);
  }
  return pieces;
}

glm::vec3 viewerSide(const QuadMesh& mesh, const Piece& piece) {
  Aabb box;
  for (std::uint32_t q : piece.quads)
    for (std::uint32_t v : mesh.quads[q]) box.extend(mesh.positions[v]);
  const float half = std::max(box.size().x * 0.5f, 1e-6f);
  return glm::normalize(glm::vec3(std::clamp(box.centre().x / half, -1.0f, 1.0f), 1.0f, 0.0f));
}

namespace {

// The inner edges of a spanning tree of the piece's faces, grown by distance across the surface
// from the face the viewer sees most of.
std::set<Edge> faceTree(const QuadMesh& mesh, const Piece& piece,
                        const std::vector<std::vector<std::pair<std::uint32_t, Edge>>>& links) {
  const std::size_t n = piece.quads.size();
  std::vector<glm::vec3> centre(n);
  for (std::size_t i = 0; i < n; ++i) centre[i] = quadCentroid(mesh, piece.quads[i]);
  const glm::vec3 side = viewerSide(mesh, piece);
  std::uint32_t seed = 0;
  for (std::uint32_t i = 1; i < n; ++i)
    if (glm::dot(centre[i], side) > glm::dot(centre[seed], side)) seed = i;
  std::vector<double> dist(n, 1e300);
  std::vector<bool> done(n, false);
  std::vector<Edge> via(n);
  std::set<Edge> tree;
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[seed] = 0;
  open.push({0.0, seed});
  while (!open.empty()) {
    const auto [d, f] = open.top();
    open.pop();
    if (done[f]) continue;
    done[f] = true;
    if (f != seed) tree.insert(via[f]);
    for (const auto& [g, e] : links[f]) {
      const double nd = d + glm::length(centre[g] - centre[f]);
      if (!done[g] && nd < dist[g]) dist[g] = nd, via[g] = e, open.push({nd, g});
    }
  }
  return tree;
}

// Glues back every cut edge that dangles at a vertex no other cut or open edge reaches; a closed
// piece (no open edges) keeps one.
void glueDangling(std::set<Edge>& cut, const std::vector<Edge>& open) {
  std::map<std::uint32_t, int> degree;
  std::map<std::uint32_t, std::vector<Edge>> cutAt;
  for (const Edge& e : cut) {
    ++degree[e.first], ++degree[e.second];
    cutAt[e.first].push_back(e), cutAt[e.second].push_back(e);
  }
  for (const Edge& e : open)
    if (!cut.count(e)) ++degree[e.first], ++degree[e.second];
  std::queue<std::uint32_t> dangling;
  for (const auto& [v, d] : degree)
    if (d == 1) dangling.push(v);
  while (!dangling.empty()) {
    const std::uint32_t v = dangling.front();
    dangling.pop();
    if (degree[v] != 1 || (open.empty() && cut.size() <= 1)) continue;
    Edge e{};
    for (const Edge& c : cutAt[v])
      if (cut.count(c)) e = c;
    if (!cut.erase(e)) continue;
    --degree[e.first];
    --degree[e.second];
    const std::uint32_t other = e.first == v ? e.second : e.first;
    if (degree[other] == 1) dangling.push(other);
  }
}

}  // namespace

void cutToDisc(const QuadMesh& mesh, Piece& piece) {
  const std::vector<EdgeUse> uses = edgeUses(mesh, piece.quads);
  std::vector<std::vector<std::pair<std::uint32_t, Edge>>> links(piece.quads.size());
  std::vector<Edge> inner, open;  // edges two faces share; open or non-manifold edges
  forEachEdge(uses, [&](std::size_t first, std::size_t count) {
    const Edge e = uses[first].edge;
    if (count != 2 || uses[first].quad == uses[first + 1].quad) {
      open.push_back(e);
      if (count > 2) piece.cut.insert(e);
      return;
    }
    inner.push_back(e);
    links[uses[first].quad].push_back({uses[first + 1].quad, e});
    links[uses[first + 1].quad].push_back({uses[first].quad, e});
  });
  const std::set<Edge> tree = faceTree(mesh, piece, links);
  for (const Edge& e : inner)
    if (!tree.count(e)) piece.cut.insert(e);
  glueDangling(piece.cut, open);
}

Chart chartOf(const QuadMesh& mesh, const Piece& piece) {
  const std::vector<EdgeUse> uses = edgeUses(mesh, piece.quads);
  UnionFind uf(piece.quads.size() * 4);
  std::set<std::uint32_t> borderVertices;
  forEachEdge(uses, [&](std::size_t first, std::size_t count) {
    const Edge e = uses[first].edge;
    if (count != 2 || piece.cut.count(e) || uses[first].quad == uses[first + 1].quad) {
      borderVertices.insert(e.first);
      borderVertices.insert(e.second);
      return;
    }
    const auto& qa = mesh.quads[piece.quads[uses[first].quad]];
    const auto& qb = mesh.quads[piece.quads[uses[first + 1].quad]];
    for (std::uint32_t v : {e.first, e.second})
      uf.join(uses[first].quad * 4 + std::uint32_t(cornerOf(qa, v)), uses[first + 1].quad * 4 + std::uint32_t(cornerOf(qb, v)));
  });
  Chart c;
  c.corners.resize(piece.quads.size());
  std::map<std::uint32_t, std::uint32_t> vertexOfRoot;
  for (std::uint32_t i = 0; i < piece.quads.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      auto [it, fresh] = vertexOfRoot.emplace(uf.find(i * 4 + std::uint32_t(k)), std::uint32_t(c.meshVertex.size()));
      if (fresh) {
        const std::uint32_t v = mesh.quads[piece.quads[i]][k];
        c.meshVertex.push_back(v);
        c.onBorder.push_back(borderVertices.count(v) > 0);
      }
      c.corners[i][k] = it->second;
    }
  return c;
}

bool cutTowards(const QuadMesh& mesh, Piece& piece, std::uint32_t target) {
  const std::vector<EdgeUse> uses = edgeUses(mesh, piece.quads);
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, float>>> next;
  std::set<std::uint32_t> sources;
  const glm::vec3 side = viewerSide(mesh, piece);
  forEachEdge(uses, [&](std::size_t first, std::size_t count) {
    const Edge e = uses[first].edge;
    if (count != 2 || piece.cut.count(e)) {
      sources.insert(e.first);
      sources.insert(e.second);
      if (count != 2) return;
    }
    glm::vec3 normal(0.0f);
    for (std::size_t k = 0; k < count; ++k) normal += quadNormal(mesh, piece.quads[uses[first + k].quad]);
    const float facing = glm::length(normal) > 0 ? std::max(0.0f, glm::dot(glm::normalize(normal), side)) : 0.0f;
    const float cost = glm::length(mesh.positions[e.first] - mesh.positions[e.second]) * (1.0f + kVisibleSeamCost * facing);
    next[e.first].push_back({e.second, cost});
    next[e.second].push_back({e.first, cost});
  });
  if (sources.empty() || sources.count(target)) return false;
  std::map<std::uint32_t, double> dist;
  std::map<std::uint32_t, std::uint32_t> from;
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (std::uint32_t s : sources) dist[s] = 0, open.push({0.0, s});
  std::set<std::uint32_t> done;
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (!done.insert(v).second) continue;
    if (v == target) break;
    for (const auto& [w, cost] : next[v]) {
      auto it = dist.find(w);
      if (it == dist.end() || d + cost < it->second) {
        dist[w] = d + cost;
        from[w] = v;
        open.push({d + cost, w});
      }
    }
  }
  if (!done.count(target)) return false;
  for (std::uint32_t v = target; !sources.count(v); v = from[v]) piece.cut.insert(edgeOf(v, from[v]));
  ++piece.extraCuts;
  return true;
}

std::vector<Piece> splitPiece(const QuadMesh& mesh, const Piece& piece, std::uint32_t a, std::uint32_t b) {
  const std::vector<EdgeUse> uses = edgeUses(mesh, piece.quads);
  const std::size_t n = piece.quads.size();
  std::vector<std::vector<std::uint32_t>> links(n);
  forEachEdge(uses, [&](std::size_t first, std::size_t count) {
    if (count != 2) return;
    links[uses[first].quad].push_back(uses[first + 1].quad);
    links[uses[first + 1].quad].push_back(uses[first].quad);
  });
  std::vector<glm::vec3> centre(n);
  for (std::size_t i = 0; i < n; ++i) centre[i] = quadCentroid(mesh, piece.quads[i]);
  // Distances across the surface from the seeds; each quad takes the label of its nearer seed.
  auto grow = [&](const std::vector<std::uint32_t>& seeds, std::vector<int>& label) {
    std::vector<double> dist(n, 1e300);
    label.assign(n, -1);
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    for (std::size_t s = 0; s < seeds.size(); ++s) dist[seeds[s]] = 0, label[seeds[s]] = int(s), open.push({0.0, seeds[s]});
    while (!open.empty()) {
      const auto [d, f] = open.top();
      open.pop();
      if (d > dist[f]) continue;
      for (std::uint32_t g : links[f]) {
        const double nd = d + glm::length(centre[g] - centre[f]);
        if (nd < dist[g]) dist[g] = nd, label[g] = label[f], open.push({nd, g});
      }
    }
    return dist;
  };
  std::vector<int> label;
  if (a == b) {
    const std::vector<double> dist = grow({a}, label);
    for (std::uint32_t i = 0; i < n; ++i)
      if (dist[i] < 1e300 && dist[i] > dist[b]) b = i;
  }
  if (a == b) b = a == 0 ? std::uint32_t(n - 1) : 0;
  grow({a, b}, label);
  std::vector<std::uint32_t> sides[2];
  for (std::uint32_t i = 0; i < n; ++i) sides[label[i] == 1 ? 1 : 0].push_back(piece.quads[i]);
  std::vector<Piece> out = connectedPieces(mesh, sides[0]);
  for (Piece& p : connectedPieces(mesh, sides[1])) out.push_back(std::move(p));
  return out;
}

}  // namespace bm::uv
