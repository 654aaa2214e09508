// Flattening a cut piece for the UV unwrap: least squares conformal maps, then as-rigid-as-
// possible iterations (contract in uv_chart.h, method in uv_unwrap.h). Sparse systems through
// Eigen's Cholesky factorisation.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <glm/geometric.hpp>

#include "engine/skin/uv_chart.h"
#include "engine/skin/uv_unwrap.h"

namespace bm::uv {
namespace {

// As-rigid-as-possible rounds after the conformal start: most of the area evens out in the
// first few; more than this changed no export's distortion figures by over 1%.
constexpr int kRigidIterations = 12;
// Cotangent weights of nearly flat angles are kept at this floor, so the system stays positive
// definite on the obtuse triangles a quad's second diagonal makes.
constexpr double kMinCotangent = 1e-3;
// A triangle with less surface area than this (square metres) is left out of the solves.
constexpr double kMinTriangleArea = 1e-14;

// A chart triangle: chart vertices, their coordinates in the triangle's own plane, its area and
// the weight it carries (every quad is its four triangles over both diagonals, each half).
struct Triangle {
  std::array<std::uint32_t, 3> v;
  std::array<glm::dvec2, 3> x;
  double area = 0;
};

constexpr int kQuadTriangles[4][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}};
constexpr double kTriangleWeight = 0.5;

double signedArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

// Every quad is flattened onto its own plane (normal across its diagonals) before it is split,
// so a quad that is not flat, or whose one diagonal folds it, still asks for an unfolded map; a
// triangle that is not counter-clockwise in that plane (a corner past 180 degrees) is left out.
std::vector<Triangle> chartTriangles(const QuadMesh& mesh, const Chart& chart) {
  std::vector<Triangle> tris;
  tris.reserve(chart.corners.size() * 4);
  for (const auto& corners : chart.corners) {
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = glm::dvec3(mesh.positions[chart.meshVertex[corners[k]]]);
    const glm::dvec3 n = glm::cross(p[2] - p[0], p[3] - p[1]);
    const glm::dvec3 side = p[1] - p[0] - glm::dot(p[1] - p[0], n) / std::max(glm::dot(n, n), 1e-300) * n;
    if (glm::length(n) <= 0 || glm::length(side) <= 0) continue;
    const glm::dvec3 ax = glm::normalize(side), ay = glm::normalize(glm::cross(n, ax));
    glm::dvec2 x[4];
    for (int k = 0; k < 4; ++k) x[k] = {glm::dot(p[k] - p[0], ax), glm::dot(p[k] - p[0], ay)};
    bool convex = true;
    for (const auto& t : kQuadTriangles) convex = convex && signedArea(x[t[0]], x[t[1]], x[t[2]]) > 0;
    if (!convex) {
      // Bent past 180 degrees at a corner (or folded): it asks for the rectangle of its mean sides.
      const double w = 0.5 * (glm::length(p[1] - p[0]) + glm::length(p[2] - p[3]));
      const double h = 0.5 * (glm::length(p[3] - p[0]) + glm::length(p[2] - p[1]));
      x[0] = {0, 0}, x[1] = {w, 0}, x[2] = {w, h}, x[3] = {0, h};
    }
    for (const auto& t : kQuadTriangles) {
      Triangle tri;
      for (int k = 0; k < 3; ++k) tri.v[k] = corners[t[k]], tri.x[k] = x[t[k]];
      tri.area = signedArea(tri.x[0], tri.x[1], tri.x[2]);
      if (tri.area >= kMinTriangleArea) tris.push_back(tri);
    }
  }
  return tris;
}


// Two border vertices far apart (the farthest from the first border vertex, then the farthest
// from that): the conformal map's pins.
std::pair<std::uint32_t, std::uint32_t> pins(const QuadMesh& mesh, const Chart& chart) {
  std::vector<std::uint32_t> border;
  for (std::uint32_t v = 0; v < chart.onBorder.size(); ++v)
    if (chart.onBorder[v]) border.push_back(v);
  if (border.empty())
    for (std::uint32_t v = 0; v < chart.meshVertex.size(); ++v) border.push_back(v);
  auto farthest = [&](std::uint32_t from) {
    std::uint32_t best = from;
    float d = -1;
    for (std::uint32_t v : border) {
      const float dv = glm::length(mesh.positions[chart.meshVertex[v]] - mesh.positions[chart.meshVertex[from]]);
      if (dv > d) d = dv, best = v;
    }
    return best;
  };
  const std::uint32_t a = farthest(border.front());
  return {a, farthest(a)};
}

}  // namespace

bool flattenConformal(const QuadMesh& mesh, Chart& chart) {
  const std::vector<Triangle> tris = chartTriangles(mesh, chart);
  const std::size_t n = chart.meshVertex.size();
  chart.uv.assign(n, glm::dvec2(0.0));
  if (tris.empty() || n < 3) return false;
  const auto [pa, pb] = pins(mesh, chart);
  if (pa == pb) return false;
  chart.uv[pb] = {glm::length(glm::dvec3(mesh.positions[chart.meshVertex[pa]]) - glm::dvec3(mesh.positions[chart.meshVertex[pb]])), 0.0};
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (v != pa && v != pb) unknown[v] = m++;
  // Two rows per triangle: real and imaginary parts of sum_j (z_{j+2} - z_{j+1}) U_j, scaled by
  // sqrt(weight / area), whose squares sum to the conformal energy.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(2 * tris.size()));
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    const double s = std::sqrt(kTriangleWeight / tri.area);
    for (int j = 0; j < 3; ++j) {
      const glm::dvec2 c = (tri.x[(j + 2) % 3] - tri.x[(j + 1) % 3]) * s;  // alpha + i beta
      const int row = int(2 * t);
      const std::uint32_t v = tri.v[j];
      if (unknown[v] < 0) {
        rhs[row] -= c.x * chart.uv[v].x - c.y * chart.uv[v].y;
        rhs[row + 1] -= c.y * chart.uv[v].x + c.x * chart.uv[v].y;
        continue;
      }
      const int col = 2 * unknown[v];
      entries.emplace_back(row, col, c.x);
      entries.emplace_back(row, col + 1, -c.y);
      entries.emplace_back(row + 1, col, c.y);
      entries.emplace_back(row + 1, col + 1, c.x);
    }
  }
  Eigen::SparseMatrix<double> a(Eigen::Index(2 * tris.size()), 2 * m);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> normal = Eigen::SparseMatrix<double>(a.transpose()) * a;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = solver.solve(Eigen::VectorXd(a.transpose() * rhs));
  if (solver.info() != Eigen::Success) return false;
  for (std::uint32_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) chart.uv[v] = {x[2 * unknown[v]], x[2 * unknown[v] + 1]};
  for (const glm::dvec2& u : chart.uv)
    if (!std::isfinite(u.x) || !std::isfinite(u.y)) return false;
  return true;
}

int relaxRigid(const QuadMesh& mesh, Chart& chart, const std::function<bool(const Chart&)>& keep) {
  const std::vector<Triangle> tris = chartTriangles(mesh, chart);
  const std::size_t n = chart.meshVertex.size();
  if (tris.empty() || n < 3) return 0;
  // Cotangent weight of each triangle's edge k (from vertex k to k+1), the angle at k+2.
  std::vector<std::array<double, 3>> cot(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 a = tris[t].x[k] - tris[t].x[(k + 2) % 3], b = tris[t].x[(k + 1) % 3] - tris[t].x[(k + 2) % 3];
      const double c = glm::dot(a, b) / std::max(std::abs(a.x * b.y - a.y * b.x), 1e-300);
      cot[t][k] = 0.5 * kTriangleWeight * std::max(c, kMinCotangent);
    }
  const std::uint32_t pinned = 0;  // fixes the translation; the rotations fix the rest
  auto id = [&](std::uint32_t v) { return int(v) - (v > pinned ? 1 : 0); };
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = tris[t].v[k], j = tris[t].v[(k + 1) % 3];
      const double w = cot[t][k];
      if (i != pinned) entries.emplace_back(id(i), id(i), w);
      if (j != pinned) entries.emplace_back(id(j), id(j), w);
      if (i != pinned && j != pinned) {
        entries.emplace_back(id(i), id(j), -w);
        entries.emplace_back(id(j), id(i), -w);
      }
    }
  const Eigen::Index m = Eigen::Index(n - 1);
  Eigen::SparseMatrix<double> laplacian(m, m);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) return 0;
  int round = 0;
  for (; round < kRigidIterations; ++round) {
    Eigen::VectorXd bu = Eigen::VectorXd::Zero(m), bv = Eigen::VectorXd::Zero(m);
    for (std::size_t t = 0; t < tris.size(); ++t) {
      // The rotation closest to the triangle's present map (2 x 2 polar part).
      double a = 0, b = 0, c = 0, d = 0;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = tris[t].v[k], j = tris[t].v[(k + 1) % 3];
        const glm::dvec2 du = chart.uv[i] - chart.uv[j], dx = tris[t].x[k] - tris[t].x[(k + 1) % 3];
        a += cot[t][k] * du.x * dx.x, b += cot[t][k] * du.x * dx.y;
        c += cot[t][k] * du.y * dx.x, d += cot[t][k] * du.y * dx.y;
      }
      const double angle = std::atan2(c - b, a + d), cs = std::cos(angle), sn = std::sin(angle);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = tris[t].v[k], j = tris[t].v[(k + 1) % 3];
        const glm::dvec2 dx = tris[t].x[k] - tris[t].x[(k + 1) % 3];
        const glm::dvec2 r = glm::dvec2(cs * dx.x - sn * dx.y, sn * dx.x + cs * dx.y) * cot[t][k];
        if (i != pinned) bu[id(i)] += r.x, bv[id(i)] += r.y;
        if (j != pinned) bu[id(j)] -= r.x, bv[id(j)] -= r.y;
        if (i == pinned && j != pinned) bu[id(j)] += cot[t][k] * chart.uv[pinned].x, bv[id(j)] += cot[t][k] * chart.uv[pinned].y;
        if (j == pinned && i != pinned) bu[id(i)] += cot[t][k] * chart.uv[pinned].x, bv[id(i)] += cot[t][k] * chart.uv[pinned].y;
      }
    }
    const Eigen::VectorXd u = solver.solve(bu), v = solver.solve(bv);
    if (solver.info() != Eigen::Success) break;
    std::vector<glm::dvec2> before = chart.uv;
    for (std::uint32_t k = 0; k < n; ++k)
      if (k != pinned) chart.uv[k] = {u[id(k)], v[id(k)]};
    if (keep && !keep(chart)) {
      chart.uv = std::move(before);
      break;
    }
  }
  return round;
}

std::vector<double> areaRatios(const QuadMesh& mesh, const Chart& chart) {
  const std::vector<Triangle> tris = chartTriangles(mesh, chart);
  std::vector<double> surface(chart.meshVertex.size(), 0.0), flat(chart.meshVertex.size(), 0.0);
  double totalSurface = 0, totalFlat = 0;
  for (const Triangle& t : tris) {
    const double f = std::abs(signedArea(chart.uv[t.v[0]], chart.uv[t.v[1]], chart.uv[t.v[2]]));
    totalSurface += t.area;
    totalFlat += f;
    for (std::uint32_t v : t.v) surface[v] += t.area, flat[v] += f;
  }
  std::vector<double> ratio(chart.meshVertex.size(), 1.0);
  if (totalFlat <= 0) return ratio;
  for (std::size_t v = 0; v < ratio.size(); ++v)
    if (surface[v] > 0) ratio[v] = (flat[v] / surface[v]) / (totalFlat / totalSurface);
  return ratio;
}

std::optional<std::array<std::uint32_t, 2>> foldsOrOverlaps(const Chart& chart) {
  for (std::uint32_t i = 0; i < chart.corners.size(); ++i)
    for (std::uint32_t c : chart.corners[i])
      if (!std::isfinite(chart.uv[c].x) || !std::isfinite(chart.uv[c].y)) return std::array<std::uint32_t, 2>{i, i};
  std::vector<std::array<std::uint32_t, 3>> fileTriangles;
  for (std::uint32_t i = 0; i < chart.corners.size(); ++i) {
    const auto& c = chart.corners[i];
    for (int t = 0; t < 2; ++t)  // the triangles the files hold
      if (signedArea(chart.uv[c[kQuadTriangles[t][0]]], chart.uv[c[kQuadTriangles[t][1]]], chart.uv[c[kQuadTriangles[t][2]]]) <= 0)
        return std::array<std::uint32_t, 2>{i, i};
    fileTriangles.push_back({c[0], c[1], c[2]});
    fileTriangles.push_back({c[0], c[2], c[3]});
  }
  std::vector<glm::vec2> uvs;
  uvs.reserve(chart.uv.size());
  for (const glm::dvec2& u : chart.uv) uvs.emplace_back(u);
  const auto pairs = overlappingUvTriangles(uvs, fileTriangles, 1e-9, 1);
  if (pairs.empty()) return std::nullopt;
  return std::array<std::uint32_t, 2>{pairs[0][0] / 2, pairs[0][1] / 2};
}

}  // namespace bm::uv

