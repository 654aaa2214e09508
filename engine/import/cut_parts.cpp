#include "engine/import/cut_parts.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include <glm/geometric.hpp>

#include "engine/import/edge_faces.h"
#include "engine/import/face_labels.h"
#include "engine/import/quadrangulate.h"
#include "engine/skin/transition_band.h"

namespace bm::import {
namespace {

std::string surfaceProblem(const SkinnedModel& m, const EdgeFaces& e) {
  int open = 0, over = 0;
  for (const auto& [edge, fs] : e.faces) {
    if (fs.size() == 1) ++open;
    if (fs.size() > 2) ++over;
  }
  for (const auto& f : m.faces) {
    std::set<std::uint32_t> distinct(f.begin(), f.end());
    if (f.size() < 3 || distinct.size() != f.size()) return "a face repeats a vertex (a degenerate face)";
  }
  if (over) return "non-manifold mesh: " + std::to_string(over) + " edges are shared by more than two faces";
  if (e.misoriented) return "non-manifold mesh: " + std::to_string(e.misoriented) + " edges are run the same way by two faces (flipped normals)";
  if (open) return "open mesh: " + std::to_string(open) + " edges lie on a hole; import needs a closed skin";
  // One piece: faces joined across edges.
  std::vector<std::uint32_t> comp(m.faces.size());
  std::iota(comp.begin(), comp.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (comp[x] != x) x = comp[x] = comp[comp[x]];
    return x;
  };
  for (const auto& [edge, fs] : e.faces)
    for (std::size_t k = 1; k < fs.size(); ++k) comp[find(fs[k])] = find(fs[0]);
  std::set<std::uint32_t> roots;
  for (std::uint32_t f = 0; f < m.faces.size(); ++f) roots.insert(find(f));
  if (roots.size() > 1) return "the mesh is in " + std::to_string(roots.size()) + " separate pieces; import needs one closed skin";
  return {};
}

using FaceAdjacency = std::vector<std::vector<std::pair<std::uint32_t, Edge>>>;

// The faces of a and b within `bandRings` face rings of their cut, free to change sides; ring[f]
// is each one's ring (-1 for every other face).
std::vector<std::uint32_t> cutBand(const FaceAdjacency& adj, const std::vector<Slot>& label, Slot a, Slot b,
                                   int bandRings, std::vector<int>& ring) {
  ring.assign(label.size(), -1);
  std::vector<std::uint32_t> band, frontier;
  for (std::uint32_t f = 0; f < label.size(); ++f)
    if (label[f] == a || label[f] == b)
      for (const auto& [g, edge] : adj[f])
        if ((label[g] == a || label[g] == b) && label[g] != label[f]) {
          ring[f] = 0, frontier.push_back(f), band.push_back(f);
          break;
        }
  for (int r = 1; r <= bandRings; ++r) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t f : frontier)
      for (const auto& [g, edge] : adj[f])
        if (ring[g] < 0 && (label[g] == a || label[g] == b)) ring[g] = r, next.push_back(g), band.push_back(g);
    frontier = std::move(next);
  }
  // A side with no face left outside the band (a short end part, a hand) keeps its faces
  // furthest from the cut fixed, so the cut cannot swallow it.
  for (Slot side : {a, b}) {
    bool outside = false;
    for (std::uint32_t f : band)
      for (const auto& [g, edge] : adj[f])
        outside = outside || (ring[g] < 0 && inSubtree(label[g], b) == (side == b));
    if (outside) continue;
    int far = 0;
    for (std::uint32_t f : band)
      if (label[f] == side) far = std::max(far, ring[f]);
    band.erase(std::remove_if(band.begin(), band.end(), [&](std::uint32_t f) {
      const bool fixed = label[f] == side && ring[f] == far;
      if (fixed) ring[f] = -1;
      return fixed;
    }), band.end());
  }
  return band;
}

// Moves the cut between a and its distal neighbour b onto the shortest edge loop near where the
// weights put it: the faces of a and b within a few rings of the cut are free to change sides,
// and a minimum cut through them (each edge costing one, plus a little for its distance from the
// weights' half level, so the loop nearest the joint wins among equally short ones) separates the
// rest of a's side from the rest of b's. A jagged cut becomes the edge ring around the limb.
void refineCut(const SkinnedModel& m, const EdgeFaces& e, const std::vector<SlotWeights>& w, std::vector<Slot>& label,
               Slot a, Slot b, int bandRings) {
  // Edge costs in these units.
  constexpr int kEdgeCost = 1000, kOffHalfCost = 100;
  FaceAdjacency adj(m.faces.size());
  for (const auto& [edge, fs] : e.faces)
    if (fs.size() == 2) adj[fs[0]].push_back({fs[1], edge}), adj[fs[1]].push_back({fs[0], edge});
  std::vector<int> ring;
  const std::vector<std::uint32_t> band = cutBand(adj, label, a, b, bandRings, ring);
  if (band.empty()) return;
  // Nodes: band faces 0..n-1, source n (a's side), sink n + 1 (b's side).
  const int n = static_cast<int>(band.size()), src = n, snk = n + 1;
  std::map<std::uint32_t, int> node;
  for (int i = 0; i < n; ++i) node[band[i]] = i;
  struct Arc { int to, cap, rev; };
  std::vector<std::vector<Arc>> g(n + 2);
  auto arc = [&](int u, int v, int c) {
    g[u].push_back({v, c, static_cast<int>(g[v].size())});
    g[v].push_back({u, c, static_cast<int>(g[u].size()) - 1});
  };
  for (int i = 0; i < n; ++i)
    for (const auto& [h, edge] : adj[band[i]]) {
      const float half = 0.5f * (beyond(w[edge.first], b) + beyond(w[edge.second], b));
      const int cost = kEdgeCost + static_cast<int>(kOffHalfCost * 2 * std::abs(half - 0.5f));
      auto it = node.find(h);
      if (it != node.end()) {
        if (it->second > i) arc(i, it->second, cost);
      } else arc(i, inSubtree(label[h], b) ? snk : src, cost);
    }
  // Edmonds-Karp: the flow is a few dozen edges' cost, so few augmenting paths.
  for (;;) {
    std::vector<std::pair<int, int>> via(n + 2, {-1, -1});
    std::vector<int> queue{src};
    via[src] = {src, -1};
    for (std::size_t q = 0; q < queue.size() && via[snk].first < 0; ++q)
      for (int k = 0; k < static_cast<int>(g[queue[q]].size()); ++k) {
        const Arc& x = g[queue[q]][k];
        if (x.cap > 0 && via[x.to].first < 0) via[x.to] = {queue[q], k}, queue.push_back(x.to);
      }
    if (via[snk].first < 0) break;
    int push = 1 << 30;
    for (int v = snk; v != src; v = via[v].first) push = std::min(push, g[via[v].first][via[v].second].cap);
    for (int v = snk; v != src; v = via[v].first) {
      Arc& x = g[via[v].first][via[v].second];
      x.cap -= push;
      g[x.to][x.rev].cap += push;
    }
  }
  // Faces still reached from the source lie on a's side.
  std::vector<bool> reached(n + 2, false);
  std::vector<int> stack{src};
  reached[src] = true;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (const Arc& x : g[u])
      if (x.cap > 0 && !reached[x.to]) reached[x.to] = true, stack.push_back(x.to);
  }
  for (int i = 0; i < n; ++i) label[band[i]] = reached[i] ? a : b;
}

// A loop vertex this share of the loop's size from x = 0 is on the midplane (a symmetric
// model's midline vertices, up to the rounding of its export).
constexpr float kMidplaneShare = 1e-4f;

// The interface between two slots' regions as one ordered loop of vertices, following the
// directed edges of slot a's faces; empty with `problem` set when it is not one simple loop.
std::vector<std::uint32_t> interfaceLoop(const SkinnedModel& m, const std::vector<Slot>& label, Slot a, Slot b,
                                         const EdgeFaces& e, std::string& problem) {
  std::map<std::uint32_t, std::uint32_t> next;  // along a's faces
  for (std::uint32_t f = 0; f < m.faces.size(); ++f) {
    if (label[f] != a) continue;
    for (std::size_t i = 0; i < m.faces[f].size(); ++i) {
      const std::uint32_t u = m.faces[f][i], v = m.faces[f][(i + 1) % m.faces[f].size()];
      const auto& fs = e.faces.at(undirected(u, v));
      const std::uint32_t other = fs[0] == f ? fs[1] : fs[0];
      if (label[other] != b) continue;
      if (!next.emplace(u, v).second) {
        problem = "branches at a vertex";
        return {};
      }
    }
  }
  if (next.empty()) {
    problem = "is missing: the two parts do not touch";
    return {};
  }
  // Start at the highest vertex (then the most forward), so the order does not depend on faces;
  // a loop that crosses the midplane (a centre part's) at its highest vertex there, so that its
  // start is its own mirror image, as the ring convention has it (engine/quad/quad_kit.h) and a
  // transition band on it is symmetric.
  float extent = 0;
  for (const auto& [u, v] : next) extent = std::max(extent, glm::length(m.positions[u] - m.positions[next.begin()->first]));
  const float onMidplane = kMidplaneShare * extent;
  bool crosses = false;
  for (const auto& [u, v] : next) crosses = crosses || std::abs(m.positions[u].x) <= onMidplane;
  std::uint32_t start = next.begin()->first;
  bool found = false;
  for (const auto& [u, v] : next) {
    if (crosses && std::abs(m.positions[u].x) > onMidplane) continue;
    // Heights and places within the midplane's tolerance are ties, so that a left loop and
    // its mirror image start at mirror-image vertices; the last tie goes to the one nearer x = 0.
    const glm::vec3 p = m.positions[u], s = m.positions[start];
    const bool higher = p.y > s.y + onMidplane, level = std::abs(p.y - s.y) <= onMidplane;
    const bool ahead = p.z > s.z + onMidplane, even = std::abs(p.z - s.z) <= onMidplane;
    if (!found || higher || (level && (ahead || (even && std::abs(p.x) < std::abs(s.x))))) start = u;
    found = true;
  }
  std::vector<std::uint32_t> loop{start};
  for (std::uint32_t at = next.at(start); at != start; at = next.at(at)) {
    if (loop.size() > next.size() || !next.count(at)) {
      problem = "is not one closed loop";
      return {};
    }
    loop.push_back(at);
  }
  if (loop.size() != next.size()) {
    problem = "is " + std::string("more than one loop (") + std::to_string(next.size()) + " edges, " +
              std::to_string(loop.size()) + " in the first loop)";
    return {};
  }
  return loop;
}

// The cut between a and b on the first band width (in face rings) whose minimum loop has the
// border's vertex count; when none has, the minimum loop one ring round the weights' cut.
void chooseCut(const SkinnedModel& m, const EdgeFaces& e, const std::vector<SlotWeights>& w, std::vector<Slot>& label,
               Slot a, Slot b) {
  // Wider bands find shorter loops further from the joint; this many rings at most.
  constexpr int kMaxBandRings = 4;
  const std::size_t want = static_cast<std::size_t>(borderVertexCount(*borderKind(a, b)));
  // A loop that leaves either side less than this share of the faces the weights gave it is no
  // cut at the joint, however short: on a fine mesh the shortest loop of the count can be a
  // patch of the sole (its other count is banded instead).
  constexpr float kKeptShare = 0.25f;
  auto faces = [](const std::vector<Slot>& l, Slot s) { return std::count(l.begin(), l.end(), s); };
  const auto facesA = faces(label, a), facesB = faces(label, b);
  std::string why;
  const std::size_t found = interfaceLoop(m, label, a, b, e, why).size();
  if (found == want) return;
  // Without a loop of the count, the shortest loop next to the weights' cut (the edge ring round
  // the limb rather than a staircase), which a transition band then takes to the count.
  std::vector<Slot> shortest;
  std::size_t shortestSize = found ? found : SIZE_MAX;
  for (int rings = 1; rings <= kMaxBandRings; ++rings) {
    std::vector<Slot> trial = label;
    refineCut(m, e, w, trial, a, b, rings);
    why.clear();
    const bool keeps = faces(trial, a) >= kKeptShare * facesA && faces(trial, b) >= kKeptShare * facesB;
    const std::size_t size = keeps ? interfaceLoop(m, trial, a, b, e, why).size() : 0;
    if (size == want) {
      label = std::move(trial);
      return;
    }
    if (rings == 1 && size > 0 && size < shortestSize) shortest = std::move(trial), shortestSize = size;
  }
  if (!shortest.empty()) label = std::move(shortest);
}

// The n x n quads (n even, 4n the tail border's count) centred on vertex `centre`: its faces,
// grown n / 2 - 1 times by the faces at their vertices; empty unless every face of the patch and
// around it is an abdomen quad. `hole` gets the patch's rim, reversed (the hole's side).
std::vector<std::uint32_t> tailPatch(const SkinnedModel& m, const std::vector<Slot>& label,
                                     const std::map<std::uint32_t, std::vector<std::uint32_t>>& facesOf,
                                     std::uint32_t centre, int n, std::vector<std::uint32_t>& hole) {
  auto facesAt = [&](std::uint32_t v) -> const std::vector<std::uint32_t>& { return facesOf.at(v); };
  std::set<std::uint32_t> patch(facesAt(centre).begin(), facesAt(centre).end());
  for (int grow = 1; grow < n / 2; ++grow) {
    std::set<std::uint32_t> more = patch;
    for (std::uint32_t f : patch)
      for (std::uint32_t v : m.faces[f]) more.insert(facesAt(v).begin(), facesAt(v).end());
    patch = std::move(more);
  }
  if (patch.size() != static_cast<std::size_t>(n * n)) return {};
  for (std::uint32_t f : patch) {
    if (label[f] != Slot::Abdomen || m.faces[f].size() != 4) return {};
    for (std::uint32_t v : m.faces[f])
      for (std::uint32_t g : facesAt(v))
        if (label[g] != Slot::Abdomen) return {};
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::uint32_t f : patch)
    for (int i = 0; i < 4; ++i) ++edges[{m.faces[f][i], m.faces[f][(i + 1) % 4]}];
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [e, c] : edges)
    if (!edges.count({e.second, e.first})) next[e.second] = e.first;  // reversed: the hole's side
  if (next.size() != static_cast<std::size_t>(4 * n)) return {};
  hole.clear();
  std::uint32_t at = next.begin()->first;
  for (std::size_t k = 0; k < next.size(); ++k, at = next[at]) hole.push_back(at);
  if (at != next.begin()->first || std::set<std::uint32_t>(hole.begin(), hole.end()).size() != hole.size()) return {};
  return {patch.begin(), patch.end()};
}

// The abdomen's tail border when the model has no tail: n x n quads around a midline abdomen
// vertex towards the rump (down the spine from the chest, and back), removed to a hole of the
// tail border's count, 4n.
void cutTailHole(SkinnedModel& m, std::vector<Slot>& label, std::vector<bool>& removed,
                 std::vector<std::uint32_t>& hole, std::string& problem) {
  const int n = borderVertexCount(BorderKind::AbdomenTail) / 4;
  glm::vec3 chest(0), abd(0);
  int nc = 0, na = 0;
  std::map<std::uint32_t, std::vector<std::uint32_t>> facesOf;
  for (std::uint32_t f = 0; f < m.faces.size(); ++f)
    for (std::uint32_t v : m.faces[f]) {
      facesOf[v].push_back(f);
      if (label[f] == Slot::Chest) chest += m.positions[v], ++nc;
      if (label[f] == Slot::Abdomen) abd += m.positions[v], ++na;
    }
  if (!nc || !na) return;
  const glm::vec3 caudal = glm::normalize(abd / float(na) - chest / float(nc));
  const glm::vec3 toward = glm::normalize(caudal + glm::vec3(0, 0, -1));
  // The rig export closes a missing tail's border with a flat grid (its quads' unit normals agree
  // to float precision; a modelled rump's patch of n x n bends by far more than this): the
  // furthest flat patch towards the rump when there is one, else the furthest patch.
  constexpr float kFlatCap = 1e-4f;
  struct Candidate {
    std::vector<std::uint32_t> faces, rim;
    float towards = 0;
    bool flat = false;
  };
  std::vector<Candidate> cands;
  for (const auto& [v, fs] : facesOf) {
    if (fs.size() != 4 || std::abs(m.positions[v].x) > 1e-4f * (1 + std::abs(m.positions[v].z))) continue;
    Candidate c;
    c.faces = tailPatch(m, label, facesOf, v, n, c.rim);
    if (c.faces.empty()) continue;
    c.towards = glm::dot(m.positions[v], toward);
    glm::vec3 normals(0);
    for (std::uint32_t f : c.faces) {
      const auto& q = m.faces[f];
      const glm::vec3 x = glm::cross(m.positions[q[2]] - m.positions[q[0]], m.positions[q[3]] - m.positions[q[1]]);
      if (glm::dot(x, x) > 0) normals += glm::normalize(x);
    }
    c.flat = glm::length(normals) >= (1 - kFlatCap) * float(c.faces.size());
    cands.push_back(std::move(c));
  }
  const Candidate* chosen = nullptr;
  for (const Candidate& c : cands)
    if (!chosen || std::make_pair(c.flat, c.towards) > std::make_pair(chosen->flat, chosen->towards)) chosen = &c;
  std::vector<std::uint32_t> faces;
  if (chosen) faces = chosen->faces, hole = chosen->rim;
  if (faces.empty()) {
    hole.clear();
    problem = "the abdomen has no " + std::to_string(n) + " x " + std::to_string(n) +
              " quad patch on its midline at the rump for its tail border";
    return;
  }
  for (std::uint32_t f : faces) removed[f] = true;
}

// A cut whose loop has another count than its border kind's: kept, and joined to a border of the
// kind's count by a transition band in each of its two parts (bandBorders), when a band can
// join the two counts (engine/skin/transition_band.h: both even or both odd, within 81:1);
// otherwise a problem naming the cut.
void bandOrRefuse(const std::string& cut, int count, BorderKind kind, CutResult& r) {
  const int want = borderVertexCount(kind);
  std::string why;
  const std::vector<int> rings = bandRingCounts(count, want, &why);
  const std::string kindName(borderKindName(kind));
  if (rings.empty()) {
    r.problems.push_back(cut + " runs along " + std::to_string(count) + " vertices, and a " + kindName + " border has " +
                         std::to_string(want) + " (" + why + "): give the model an edge loop of " +
                         std::to_string(want) + " vertices there, or of an even count");
    return;
  }
  r.notes.push_back(cut + " runs along " + std::to_string(count) + " vertices: " +
                    std::to_string(rings.size() - 1) + " row(s) of quads take it to the " + kindName + " border's " +
                    std::to_string(want));
}

// Each border of `part` whose loop has another count than its kind's gets a transition band
// inside the part to a new border of the kind's count. The two parts of a cut share its loop in
// the same order, so their new borders are laid on the same curve at the same places and meet.
void bandBorders(Slot s, CutPart& part, std::vector<std::string>& problems) {
  for (Border& b : part.borders) {
    const int want = borderVertexCount(*borderKind(s, b.neighbour));
    if (static_cast<int>(b.loop.size()) == want) continue;
    const TransitionBand band = addTransitionBand(part.skin, b.loop, want);
    if (!band.ok())
      problems.push_back("the " + std::string(slotName(s)) + " skin at its border with " +
                         std::string(slotName(b.neighbour)) + " cannot take a transition band: " + band.error);
  }
}

CutPart buildPart(const SkinnedModel& m, const std::vector<Slot>& label, const std::vector<bool>& removed, Slot s,
                  const std::vector<std::pair<Slot, std::vector<std::uint32_t>>>& loops) {
  CutPart p;
  std::map<std::uint32_t, std::uint32_t> local;
  auto index = [&](std::uint32_t v) {
    auto [it, added] = local.emplace(v, static_cast<std::uint32_t>(p.skin.positions.size()));
    if (added) p.skin.positions.push_back(m.positions[v]);
    return it->second;
  };
  for (std::uint32_t f = 0; f < m.faces.size(); ++f)
    if (label[f] == s && !removed[f])
      p.skin.quads.push_back({index(m.faces[f][0]), index(m.faces[f][1]), index(m.faces[f][2]), index(m.faces[f][3])});
  for (Slot n : neighbours(s))
    for (const auto& [other, loop] : loops)
      if (other == n) {
        Border b;
        b.neighbour = n;
        for (std::uint32_t v : loop) b.loop.push_back(index(v));
        p.borders.push_back(std::move(b));
      }
  return p;
}

// The faces of `from` that share an edge with a face of `to`: the face ring along their cut.
std::vector<std::uint32_t> ringAlong(const std::vector<std::vector<std::uint32_t>>& adj, const std::vector<Slot>& label,
                                     Slot from, Slot to) {
  std::vector<std::uint32_t> ring;
  for (std::uint32_t f = 0; f < label.size(); ++f)
    if (label[f] == from && std::any_of(adj[f].begin(), adj[f].end(), [&](std::uint32_t g) { return label[g] == to; }))
      ring.push_back(f);
  return ring;
}

// How many face rings of `side` lie behind its cut with `other`, the cut's ring first: the loops
// the cut can move into `side` and still leave it a ring. At most kMaxCutShift.
int ringsBehind(const std::vector<std::vector<std::uint32_t>>& adj, const std::vector<Slot>& label, Slot side, Slot other) {
  std::vector<int> ring(label.size(), -1);
  std::vector<std::uint32_t> frontier = ringAlong(adj, label, side, other);
  for (std::uint32_t f : frontier) ring[f] = 0;
  int depth = 0;
  while (!frontier.empty() && depth <= kMaxCutShift) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t f : frontier)
      for (std::uint32_t g : adj[f])
        if (ring[g] < 0 && label[g] == side) ring[g] = depth + 1, next.push_back(g);
    if (next.empty()) break;
    frontier = std::move(next);
    ++depth;
  }
  return std::min(depth, kMaxCutShift);
}

// Moves the cut between a and its distal neighbour b by `shift` edge loops: each step the face
// ring on one side of it changes sides (+: b's ring goes to a, the cut moves towards b's end).
void moveCut(const std::vector<std::vector<std::uint32_t>>& adj, std::vector<Slot>& label, Slot a, Slot b, int shift) {
  const Slot from = shift > 0 ? b : a, to = shift > 0 ? a : b;
  for (int k = 0; k < std::abs(shift); ++k)
    for (std::uint32_t f : ringAlong(adj, label, from, to)) label[f] = to;
}

// Every cut chosen (chooseCut) and then moved by its shift; each cut's range and shift, with a
// problem when the shift is out of its range (the cut then stays where it was found).
std::array<CutLoop, kSlotCount> chooseAndMoveCuts(const SkinnedModel& m, const EdgeFaces& e,
                                                  const std::vector<SlotWeights>& weights, const CutShifts& shifts,
                                                  std::vector<Slot>& label) {
  const auto adj = faceNeighbours(m.faces.size(), e);
  std::array<CutLoop, kSlotCount> moved;
  for (Slot s : allSlots())
    if (auto prox = proximalSlot(s)) {
      chooseCut(m, e, weights, label, *prox, s);
      CutLoop& c = moved[static_cast<int>(s)];
      c.slot = s;
      c.fewest = -ringsBehind(adj, label, *prox, s);
      c.most = ringsBehind(adj, label, s, *prox);
      c.shift = shifts[static_cast<int>(s)];
      if (c.shift < c.fewest || c.shift > c.most)
        c.problem = "the cut between " + std::string(slotName(*prox)) + " and " + std::string(slotName(s)) +
                    " can move from " + std::to_string(c.fewest) + " to " + std::to_string(c.most) + " loops, not " +
                    std::to_string(c.shift);
      else moveCut(adj, label, *prox, s, c.shift);
    }
  return moved;
}

CutPreview previewOf(const SkinnedModel& m) {
  CutPreview p;
  p.surface.positions = m.positions;
  for (const auto& f : m.faces)
    if (f.size() == 4) p.surface.quads.push_back({f[0], f[1], f[2], f[3]});
  return p;
}

}  // namespace

CutResult cutParts(const SkinnedModel& model, const JointMapping& mapping, const CutShifts& shifts) {
  CutResult r;
  bool subdivided = false;
  SkinnedModel m = quadrangulated(model, &subdivided);
  if (subdivided) r.notes.push_back("the mesh has triangles that do not pair into quads: made all quads by one Catmull-Clark step");
  const EdgeFaces e = edgeFaces(m.faces);
  r.preview = previewOf(m);
  if (std::string p = surfaceProblem(m, e); !p.empty()) {
    r.problems.push_back(p);
    return r;
  }
  const std::vector<SlotWeights> weights = slotWeights(m, mapping);
  std::vector<Slot> label = faceLabels(m, weights);
  partNonNeighbours(e, label);
  keepOneRegionPerSlot(m, e, label);
  const std::array<CutLoop, kSlotCount> moved = chooseAndMoveCuts(m, e, weights, shifts, label);
  fillNotches(m, e, label);
  keepOneRegionPerSlot(m, e, label);
  r.preview.quadSlot = label;
  for (const CutLoop& c : moved)
    if (!c.problem.empty()) r.problems.push_back(c.problem);
  for (const auto& [edge, fs] : e.faces)
    if (label[fs[0]] != label[fs[1]] && !areNeighbours(label[fs[0]], label[fs[1]])) {
      r.problems.push_back("the skin of " + std::string(slotName(label[fs[0]])) + " touches the skin of " +
                           std::string(slotName(label[fs[1]])) + ", which are not neighbours: their joints' weights overlap");
      return r;
    }
  std::array<std::vector<std::pair<Slot, std::vector<std::uint32_t>>>, kSlotCount> loops;
  std::vector<bool> removed(m.faces.size(), false);
  const bool hasTail = std::find(label.begin(), label.end(), Slot::Tail) != label.end();
  for (Slot s : allSlots()) {
    const auto prox = proximalSlot(s);
    if (!prox || (s == Slot::Tail && !hasTail)) continue;
    std::string why;
    std::vector<std::uint32_t> loop = interfaceLoop(m, label, *prox, s, e, why);
    const int want = borderVertexCount(*borderKind(*prox, s));
    const std::string cut = "the cut between " + std::string(slotName(*prox)) + " and " + std::string(slotName(s));
    const std::size_t problemsBefore = r.problems.size();
    if (!why.empty()) r.problems.push_back(cut + " " + why);
    else if (static_cast<int>(loop.size()) != want)
      bandOrRefuse(cut, static_cast<int>(loop.size()), *borderKind(*prox, s), r);
    CutLoop shown = moved[static_cast<int>(s)];
    for (std::uint32_t v : loop) shown.loop.push_back(m.positions[v]);
    if (shown.problem.empty() && r.problems.size() > problemsBefore) shown.problem = r.problems.back();
    r.preview.cuts.push_back(std::move(shown));
    loops[static_cast<int>(*prox)].push_back({s, loop});
    loops[static_cast<int>(s)].push_back({*prox, loop});
  }
  if (!hasTail) {
    std::vector<std::uint32_t> hole;
    std::string why;
    cutTailHole(m, label, removed, hole, why);
    if (!why.empty()) r.problems.push_back(why);
    else {
      loops[static_cast<int>(Slot::Abdomen)].push_back({Slot::Tail, hole});
      const int n = borderVertexCount(BorderKind::AbdomenTail) / 4;
      r.notes.push_back("no tail joints: the abdomen's tail border is a hole of " + std::to_string(n) + " x " +
                        std::to_string(n) + " quads at its rump");
    }
  }
  if (!r.ok()) return r;
  for (Slot s : allSlots())
    if (s != Slot::Tail || hasTail) r.parts[static_cast<int>(s)] = buildPart(m, label, removed, s, loops[static_cast<int>(s)]);
  for (Slot s : allSlots())
    if (r.parts[static_cast<int>(s)]) bandBorders(s, *r.parts[static_cast<int>(s)], r.problems);
  if (!r.ok()) r.parts = {};
  return r;
}

}  // namespace bm::import
