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

// One level, or false (with `problem`) when OpenMesh cannot link the quads.
bool subdivideOnce(const QuadMesh& in, Loops* loops, QuadMesh& out, std::string& problem) {
  const std::size_t V = in.positions.size(), F = in.quads.size();
  OmMesh om;
  om.reserve(V, 2 * F + V, F);
  std::vector<OmMesh::VertexHandle> vh(V);
  for (std::size_t i = 0; i < V; ++i) {
    const glm::vec3& p = in.positions[i];
    vh[i] = om.add_vertex(OmMesh::Point(p.x, p.y, p.z));
  }
  for (std::size_t k = 0; k < F; ++k) {
    const auto& q = in.quads[k];
    const OmMesh::FaceHandle f = om.add_face(vh[q[0]], vh[q[1]], vh[q[2]], vh[q[3]]);
    if (!f.is_valid() || static_cast<std::size_t>(f.idx()) != k) {
      problem = "quad " + std::to_string(k) + " (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " +
                std::to_string(q[2]) + ", " + std::to_string(q[3]) +
                ") cannot be linked: a vertex where separate fans of faces meet";
      return false;
    }
  }

  // Edge points are numbered by (smaller, larger) vertex index, not by OpenMesh's creation order,
  // so that the numbering does not depend on the faces' orientation (mirrored parts).
  const std::size_t E = om.n_edges();
  std::vector<std::array<std::uint32_t, 2>> key(E);
  for (std::size_t e = 0; e < E; ++e) {
    const auto h = om.halfedge_handle(OmMesh::EdgeHandle(static_cast<int>(e)), 0);
    const auto a = static_cast<std::uint32_t>(om.from_vertex_handle(h).idx());
    const auto b = static_cast<std::uint32_t>(om.to_vertex_handle(h).idx());
    key[e] = {std::min(a, b), std::max(a, b)};
  }
  std::vector<std::uint32_t> order(E);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key[x] < key[y]; });
  std::vector<std::uint32_t> rank(E);
  for (std::size_t r = 0; r < E; ++r) rank[order[r]] = static_cast<std::uint32_t>(r);

  auto edgeIndex = [&](std::uint32_t a, std::uint32_t b) -> long {
    const auto h = om.find_halfedge(vh[a], vh[b]);
    if (!h.is_valid()) return -1;
    return static_cast<long>(rank[static_cast<std::size_t>(om.edge_handle(h).idx())]);
  };

  // Every loop must run along edges, or its remapping would be meaningless.
  if (loops)
    for (std::size_t l = 0; l < loops->size(); ++l) {
      const auto& loop = (*loops)[l];
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        if (a >= V || b >= V || edgeIndex(a, b) < 0) {
          problem = "border loop " + std::to_string(l) + ": entries " + std::to_string(i) + " and " +
                    std::to_string((i + 1) % loop.size()) + " (vertices " + std::to_string(a) + ", " +
                    std::to_string(b) + ") are not joined by a skin edge";
          return false;
        }
      }
    }

  std::vector<glm::dvec3> facePt(F), edgePt(E);
  for (std::size_t k = 0; k < F; ++k) {
    const auto& q = in.quads[k];
    facePt[k] = ((d(in.positions[q[0]]) + d(in.positions[q[1]])) + (d(in.positions[q[2]]) + d(in.positions[q[3]]))) * 0.25;
  }
  for (std::size_t e = 0; e < E; ++e) {
    const OmMesh::EdgeHandle eh(static_cast<int>(e));
    const glm::dvec3 ends = d(in.positions[key[e][0]]) + d(in.positions[key[e][1]]);
    if (om.is_boundary(eh)) {
      edgePt[rank[e]] = ends * 0.5;
    } else {
      const auto f0 = static_cast<std::size_t>(om.face_handle(om.halfedge_handle(eh, 0)).idx());
      const auto f1 = static_cast<std::size_t>(om.face_handle(om.halfedge_handle(eh, 1)).idx());
      const auto [lo, hi] = std::minmax(f0, f1);
      edgePt[rank[e]] = (ends + (facePt[lo] + facePt[hi])) * 0.25;
    }
  }

  out.positions.resize(V + E + F);
  for (std::size_t i = 0; i < V; ++i) {
    const OmMesh::VertexHandle v = vh[i];
    const glm::dvec3 p = d(in.positions[i]);
    glm::vec3 moved = in.positions[i];
    if (om.is_isolated(v)) {
      // unused vertex: nothing to average
    } else if (om.is_boundary(v)) {
      int open = 0;
      OmMesh::HalfedgeHandle h;
      for (auto oh : om.voh_range(v))
        if (om.is_boundary(oh)) {
          ++open;
          h = oh;
        }
      if (open == 1) {
        // (prev + next) first: the same sum whichever way the border runs.
        const glm::dvec3 next = d(in.positions[static_cast<std::size_t>(om.to_vertex_handle(h).idx())]);
        const glm::dvec3 prev =
            d(in.positions[static_cast<std::size_t>(om.from_vertex_handle(om.prev_halfedge_handle(h)).idx())]);
        moved = glm::vec3(((prev + next) + 6.0 * p) * 0.125);
      }
    } else {
      glm::dvec3 faces(0), mids(0);
      double n = 0;
      for (auto oh : om.voh_range(v)) {
        mids += (p + d(in.positions[static_cast<std::size_t>(om.to_vertex_handle(oh).idx())])) * 0.5;
        faces += facePt[static_cast<std::size_t>(om.face_handle(oh).idx())];
        n += 1;
      }
      moved = glm::vec3((faces / n + 2.0 * (mids / n) + (n - 3.0) * p) / n);
    }
    out.positions[i] = moved;
  }
  for (std::size_t e = 0; e < E; ++e) out.positions[V + e] = glm::vec3(edgePt[e]);
  for (std::size_t k = 0; k < F; ++k) out.positions[V + E + k] = glm::vec3(facePt[k]);

  out.quads.clear();
  out.quads.reserve(4 * F);
  for (std::size_t k = 0; k < F; ++k) {
    const auto& q = in.quads[k];
    const auto fp = static_cast<std::uint32_t>(V + E + k);
    auto ep = [&](int a, int b) { return static_cast<std::uint32_t>(V + static_cast<std::size_t>(edgeIndex(q[a], q[b]))); };
    auto corner = [&](int i) {
      out.quads.push_back({q[i], ep(i, (i + 1) % 4), fp, ep((i + 3) % 4, i)});
    };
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

  if (loops)
    for (auto& loop : *loops) {
      std::vector<std::uint32_t> twice;
      twice.reserve(2 * loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        twice.push_back(loop[i]);
        twice.push_back(static_cast<std::uint32_t>(V + static_cast<std::size_t>(edgeIndex(loop[i], loop[(i + 1) % loop.size()]))));
      }
      loop = std::move(twice);
    }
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
