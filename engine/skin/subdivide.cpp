#include "engine/skin/subdivide.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <glm/vec3.hpp>
#include <tbb/parallel_for.h>

#include "engine/anatomy.h"
#include "engine/mesh_checks.h"

namespace bm {

namespace {

using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using Loops = std::vector<std::vector<std::uint32_t>>;

// The engine never prints; OpenMesh reports a face it cannot add on its error stream (omerr).
// We check add_face's result instead and keep that stream quiet.
void silenceOpenMesh() {
  static const bool silenced = [] {
    ::omerr().disable();
    return true;
  }();
  (void)silenced;
}

glm::dvec3 d(const glm::vec3& p) { return glm::dvec3(p); }

// One Catmull-Clark level of a quad cage: the cage linked as an OpenMesh polygon mesh, its edges
// numbered by their vertices, then the face, edge and moved vertex points and the new quads.
class Level {
 public:
  explicit Level(const QuadMesh& in) : in_(in), V_(in.positions.size()), F_(in.quads.size()) {}

  // False (with `problem`) when OpenMesh cannot link the quads.
  bool link(std::string& problem) {
    om_.reserve(V_, 2 * F_ + V_, F_);
    vh_.resize(V_);
    for (std::size_t i = 0; i < V_; ++i) {
      const glm::vec3& p = in_.positions[i];
      vh_[i] = om_.add_vertex(OmMesh::Point(p.x, p.y, p.z));
    }
    for (std::size_t k = 0; k < F_; ++k) {
      const auto& q = in_.quads[k];
      const OmMesh::FaceHandle f = om_.add_face(vh_[q[0]], vh_[q[1]], vh_[q[2]], vh_[q[3]]);
      if (!f.is_valid() || static_cast<std::size_t>(f.idx()) != k) {
        problem = "quad " + std::to_string(k) + " (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " +
                  std::to_string(q[2]) + ", " + std::to_string(q[3]) +
                  ") cannot be linked: a vertex where separate fans of faces meet";
        return false;
      }
    }
    numberEdges();
    return true;
  }

  // Every loop must run along edges, or its remapping would be meaningless.
  bool loopsOnEdges(const Loops& loops, std::string& problem) const {
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& loop = loops[l];
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        if (a >= V_ || b >= V_ || edgeIndex(a, b) < 0) {
          problem = "border loop " + std::to_string(l) + ": entries " + std::to_string(i) + " and " +
                    std::to_string((i + 1) % loop.size()) + " (vertices " + std::to_string(a) + ", " +
                    std::to_string(b) + ") are not joined by a skin edge";
          return false;
        }
      }
    }
    return true;
  }

  void points(QuadMesh& out) {
    facePoints();
    edgePoints();
    out.positions.resize(V_ + E_ + F_);
    for (std::size_t i = 0; i < V_; ++i) out.positions[i] = movedVertex(i);
    for (std::size_t e = 0; e < E_; ++e) out.positions[V_ + e] = glm::vec3(edgePt_[e]);
    for (std::size_t k = 0; k < F_; ++k) out.positions[V_ + E_ + k] = glm::vec3(facePt_[k]);
  }

  // Four quads per quad, each from a corner through its edge points and the face point.
  void quads(QuadMesh& out) const {
    out.quads.clear();
    out.quads.reserve(4 * F_);
    for (std::size_t k = 0; k < F_; ++k) {
      const auto& q = in_.quads[k];
      const auto fp = static_cast<std::uint32_t>(V_ + E_ + k);
      auto ep = [&](int a, int b) { return edgePoint(q[a], q[b]); };
      auto corner = [&](int i) { out.quads.push_back({q[i], ep(i, (i + 1) % 4), fp, ep((i + 3) % 4, i)}); };
      corner(0);
      corner(2);
      if (q[1] < q[3]) {
        corner(1);
        corner(3);
      } else {
        corner(3);
        corner(1);
      }
    }
  }

  // Each loop through the edge points between its vertices: twice as many entries.
  void remap(Loops& loops) const {
    for (auto& loop : loops) {
      std::vector<std::uint32_t> twice;
      twice.reserve(2 * loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        twice.push_back(loop[i]);
        twice.push_back(edgePoint(loop[i], loop[(i + 1) % loop.size()]));
      }
      loop = std::move(twice);
    }
  }

 private:
  // Edge points are numbered by (smaller, larger) vertex index, not by OpenMesh's creation
  // order, so that the numbering does not depend on the faces' orientation (mirrored parts).
  void numberEdges() {
    E_ = om_.n_edges();
    key_.resize(E_);
    for (std::size_t e = 0; e < E_; ++e) {
      const auto h = om_.halfedge_handle(OmMesh::EdgeHandle(static_cast<int>(e)), 0);
      const auto a = static_cast<std::uint32_t>(om_.from_vertex_handle(h).idx());
      const auto b = static_cast<std::uint32_t>(om_.to_vertex_handle(h).idx());
      key_[e] = {std::min(a, b), std::max(a, b)};
    }
    std::vector<std::uint32_t> order(E_);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key_[x] < key_[y]; });
    rank_.resize(E_);
    for (std::size_t r = 0; r < E_; ++r) rank_[order[r]] = static_cast<std::uint32_t>(r);
  }

  long edgeIndex(std::uint32_t a, std::uint32_t b) const {
    const auto h = om_.find_halfedge(vh_[a], vh_[b]);
    if (!h.is_valid()) return -1;
    return static_cast<long>(rank_[static_cast<std::size_t>(om_.edge_handle(h).idx())]);
  }
  std::uint32_t edgePoint(std::uint32_t a, std::uint32_t b) const {
    return static_cast<std::uint32_t>(V_ + static_cast<std::size_t>(edgeIndex(a, b)));
  }
  glm::dvec3 at(std::size_t v) const { return d(in_.positions[v]); }
  glm::dvec3 at(OmMesh::VertexHandle v) const { return at(static_cast<std::size_t>(v.idx())); }

  void facePoints() {
    facePt_.resize(F_);
    for (std::size_t k = 0; k < F_; ++k) {
      const auto& q = in_.quads[k];
      facePt_[k] = ((at(q[0]) + at(q[1])) + (at(q[2]) + at(q[3]))) * 0.25;
    }
  }

  void edgePoints() {
    edgePt_.resize(E_);
    for (std::size_t e = 0; e < E_; ++e) {
      const OmMesh::EdgeHandle eh(static_cast<int>(e));
      const glm::dvec3 ends = at(key_[e][0]) + at(key_[e][1]);
      if (om_.is_boundary(eh)) {
        edgePt_[rank_[e]] = ends * 0.5;
      } else {
        const auto f0 = static_cast<std::size_t>(om_.face_handle(om_.halfedge_handle(eh, 0)).idx());
        const auto f1 = static_cast<std::size_t>(om_.face_handle(om_.halfedge_handle(eh, 1)).idx());
        const auto [lo, hi] = std::minmax(f0, f1);
        edgePt_[rank_[e]] = (ends + (facePt_[lo] + facePt_[hi])) * 0.25;
      }
    }
  }

  // An inner vertex by (F + 2R + (n - 3)P) / n; a border vertex with one open edge each way by
  // the border's crease rule; an unused vertex, or a border vertex where open fans meet, stays.
  glm::vec3 movedVertex(std::size_t i) const {
    const OmMesh::VertexHandle v = vh_[i];
    const glm::dvec3 p = at(i);
    if (om_.is_isolated(v)) return in_.positions[i];
    if (om_.is_boundary(v)) {
      int open = 0;
      OmMesh::HalfedgeHandle h;
      for (auto oh : om_.voh_range(v))
        if (om_.is_boundary(oh)) {
          ++open;
          h = oh;
        }
      if (open != 1) return in_.positions[i];
      // (prev + next) first: the same sum whichever way the border runs.
      const glm::dvec3 next = at(om_.to_vertex_handle(h)), prev = at(om_.from_vertex_handle(om_.prev_halfedge_handle(h)));
      return glm::vec3(((prev + next) + 6.0 * p) * 0.125);
    }
    glm::dvec3 faces(0), mids(0);
    double n = 0;
    for (auto oh : om_.voh_range(v)) {
      mids += (p + at(om_.to_vertex_handle(oh))) * 0.5;
      faces += facePt_[static_cast<std::size_t>(om_.face_handle(oh).idx())];
      n += 1;
    }
    return glm::vec3((faces / n + 2.0 * (mids / n) + (n - 3.0) * p) / n);
  }

  const QuadMesh& in_;
  const std::size_t V_, F_;
  std::size_t E_ = 0;
  OmMesh om_;
  std::vector<OmMesh::VertexHandle> vh_;
  std::vector<std::array<std::uint32_t, 2>> key_;
  std::vector<std::uint32_t> rank_;
  std::vector<glm::dvec3> facePt_, edgePt_;
};

// One level, or false (with `problem`) when OpenMesh cannot link the quads.
bool subdivideOnce(const QuadMesh& in, Loops* loops, QuadMesh& out, std::string& problem) {
  Level level(in);
  if (!level.link(problem)) return false;
  if (loops && !level.loopsOnEdges(*loops, problem)) return false;
  level.points(out);
  level.quads(out);
  if (loops) level.remap(*loops);
  return true;
}

}  // namespace

QuadMesh subdivideCatmullClark(const QuadMesh& mesh, int levels, Loops* borderLoops, SubdivideStats* stats) {
  SubdivideStats st;
  st.verticesBefore = st.verticesAfter = mesh.positions.size();
  st.quadsBefore = st.quadsAfter = mesh.quads.size();
  auto finish = [&](QuadMesh m) {
    if (stats) *stats = st;
    return m;
  };
  if (levels <= 0) return finish(mesh);
  if (levels > kMaxSubdivideLevels) {
    st.problem = std::to_string(levels) + " subdivision levels asked, " + std::to_string(kMaxSubdivideLevels) +
                 " applied (each level multiplies the quad count by 4)";
    levels = kMaxSubdivideLevels;
  }
  // Our own checks name the first bad quad better than a failed add_face can.
  const QuadTopologyReport topo = checkQuadTopology(mesh);
  if (!topo.ok()) {
    st.problem = "not subdivided: " + topo.firstProblem;
    return finish(mesh);
  }
  silenceOpenMesh();

  QuadMesh cur = mesh;
  Loops loops = borderLoops ? *borderLoops : Loops{};
  for (int l = 0; l < levels; ++l) {
    QuadMesh next;
    std::string problem;
    if (!subdivideOnce(cur, borderLoops ? &loops : nullptr, next, problem)) {
      st.problem = "not subdivided: " + problem;
      return finish(mesh);  // loops untouched too
    }
    cur = std::move(next);
  }
  cur.version = mesh.version + 1;
  st.levels = levels;
  st.verticesAfter = cur.positions.size();
  st.quadsAfter = cur.quads.size();
  if (borderLoops) *borderLoops = std::move(loops);
  return finish(std::move(cur));
}

PartAsset subdividedPart(const PartAsset& part, int levels, SubdivideStats* stats) {
  PartAsset p = part;
  Loops loops;
  for (const Border& b : part.borders) loops.push_back(b.loop);
  p.skin = subdivideCatmullClark(part.skin, levels, &loops, stats);
  for (std::size_t i = 0; i < loops.size(); ++i) p.borders[i].loop = std::move(loops[i]);
  return p;
}

Library subdividedLibrary(const Library& lib, int levels, std::vector<std::string>* problems) {
  if (levels > kMaxSubdivideLevels) {
    if (problems)
      problems->push_back(std::to_string(levels) + " subdivision levels asked, " +
                          std::to_string(kMaxSubdivideLevels) + " applied");
    levels = kMaxSubdivideLevels;
  }
  Library out = lib;
  if (levels <= 0) return out;
  // Flatten so that the parts subdivide in parallel; each writes only its own entry, and the
  // problems are gathered in library order afterwards, so the result does not depend on timing.
  std::vector<std::pair<std::size_t, std::size_t>> at;
  for (std::size_t a = 0; a < out.animals.size(); ++a)
    for (std::size_t k = 0; k < out.animals[a].parts.size(); ++k)
      if (out.animals[a].parts[k]) at.push_back({a, k});
  std::vector<std::string> why(at.size());
  tbb::parallel_for(std::size_t(0), at.size(), [&](std::size_t i) {
    auto& slot = out.animals[at[i].first].parts[at[i].second];
    SubdivideStats st;
    auto p = std::make_shared<const PartAsset>(subdividedPart(*slot, levels, &st));
    if (!st.problem.empty()) why[i] = st.problem;
    slot = std::move(p);
  });
  if (problems)
    for (std::size_t i = 0; i < at.size(); ++i)
      if (!why[i].empty()) {
        const auto& part = *out.animals[at[i].first].parts[at[i].second];
        problems->push_back(part.animal + " " + std::string(slotName(part.slot)) + ": " + why[i]);
      }
  return out;
}

}  // namespace bm
