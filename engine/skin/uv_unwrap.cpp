// The UV unwrap of a welded skin (contract and method in uv_unwrap.h): pieces cut to discs and
// flattened (uv_cut.cpp, uv_flatten.cpp), then packed (uv_pack.cpp); and the checks of a layout.
#include "engine/skin/uv_unwrap.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <set>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "engine/skin/uv_chart.h"

namespace bm {
namespace {

// Step 3 cuts towards a vertex whose area ratio (uv_chart.h areaRatios) is past this factor
// either way: a conformal map of a closed tip shrinks it by far more; past 3x a painted texture
// visibly blurs or crowds.
constexpr double kMaxAreaStretch = 3.0;
// Seam paths step 3 may add to one piece: a foot with five closed toes and a heel needs about
// that many; more would cut a piece into strips.
constexpr int kMaxExtraCuts = 8;
// Seams cut towards a folded quad before its piece is split (step 4): most folds sit at the end
// of a claw or toe that one more seam frees.
constexpr int kFoldCuts = 4;

// Bisection steps along the path from the conformal map to the rigid one (step 2's fallback):
// eight find the furthest unfolded point to 1/256 of the way.
constexpr int kBlendSteps = 8;

bool unfolded(const uv::Chart& c) { return !uv::foldsOrOverlaps(c); }

// The largest s1 / s2 of the map of the chart's triangles (a, b, c), (a, c, d): how thin the
// thinnest UV triangle is drawn against its shape on the surface.
double worstAngle(const QuadMesh& mesh, const uv::Piece& piece, const uv::Chart& chart) {
  double worst = 1;
  for (std::size_t i = 0; i < piece.quads.size(); ++i)
    for (int t = 0; t < 2; ++t) {
      const int corner[3] = {0, t == 0 ? 1 : 2, t == 0 ? 2 : 3};
      glm::dvec3 p[3];
      glm::dvec2 u[3];
      for (int k = 0; k < 3; ++k) {
        p[k] = glm::dvec3(mesh.positions[mesh.quads[piece.quads[i]][std::size_t(corner[k])]]);
        u[k] = chart.uv[chart.corners[i][std::size_t(corner[k])]];
      }
      const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0], n = glm::cross(e1, e2);
      if (glm::length(n) < 1e-14) continue;
      const glm::dvec3 ax = glm::normalize(e1), ay = glm::normalize(glm::cross(n, e1));
      const glm::dmat2 x(glm::dot(e1, ax), glm::dot(e1, ay), glm::dot(e2, ax), glm::dot(e2, ay));
      const glm::dmat2 j = glm::dmat2(u[1] - u[0], u[2] - u[0]) * glm::inverse(x);
      const double tr = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
      const double det = std::abs(glm::determinant(j));
      const double root = std::sqrt(std::max(0.0, tr * tr - 4 * det * det));
      const double s2 = std::sqrt(std::max(0.0, (tr - root) / 2));
      worst = std::max(worst, s2 > 0 ? std::sqrt((tr + root) / 2) / s2 : 1e30);
    }
  return worst;
}

// When the rigid map overlaps itself and the conformal one does not (on the finer cages most
// often a few thin triangles where a seam ends, whose sides the rigid iterations push together):
// the furthest map along the straight path from the conformal map to the rigid one that neither
// folds nor overlaps nor draws a triangle thinner than either of the two maps does (right at the
// overlap a triangle is squeezed to a sliver), then rigid rounds from it as long as each keeps to
// the same. So the piece keeps most of the rigid map's even area instead of all of the conformal
// map's spread (the dog's chest: vertex area ratios p5 0.25 conformal; the layout's area p5
// 0.63 -> 0.92).
uv::Chart nearestUnfolded(const QuadMesh& mesh, const uv::Piece& piece, const uv::Chart& conformal, const uv::Chart& rigid) {
  const double thinnest = std::max(worstAngle(mesh, piece, conformal), worstAngle(mesh, piece, rigid));
  const auto fine = [&](const uv::Chart& c) { return unfolded(c) && worstAngle(mesh, piece, c) <= thinnest; };
  uv::Chart best = conformal, mix = conformal;
  double good = 0, bad = 1;
  for (int i = 0; i < kBlendSteps; ++i) {
    const double t = 0.5 * (good + bad);
    for (std::size_t k = 0; k < mix.uv.size(); ++k) mix.uv[k] = conformal.uv[k] * (1 - t) + rigid.uv[k] * t;
    if (fine(mix)) good = t, best.uv = mix.uv;
    else bad = t;
  }
  uv::relaxRigid(mesh, best, fine);
  return best;
}

// Steps 2-3 for one piece already cut to a disc: the quads of a fold or overlap in its map, if
// it has one.
std::optional<std::array<std::uint32_t, 2>> flattenCut(const QuadMesh& mesh, uv::Piece& piece, uv::Chart& chart) {
  for (int extra = 0;; ++extra) {
    chart = uv::chartOf(mesh, piece);
    if (!uv::flattenConformal(mesh, chart)) {
      chart.uv.assign(chart.meshVertex.size(), glm::dvec2(0.0));  // no area: a point
      return std::nullopt;
    }
    if (extra == kMaxExtraCuts) break;
    const std::vector<double> ratio = uv::areaRatios(mesh, chart);
    std::uint32_t worst = 0;
    double worstStretch = 0;
    for (std::uint32_t v = 0; v < ratio.size(); ++v) {
      const double s = std::max(ratio[v], 1.0 / std::max(ratio[v], 1e-12));
      if (!chart.onBorder[v] && s > worstStretch) worstStretch = s, worst = v;
    }
    if (worstStretch <= kMaxAreaStretch || !uv::cutTowards(mesh, piece, chart.meshVertex[worst])) break;
  }
  const uv::Chart conformal = chart;
  uv::relaxRigid(mesh, chart);
  if (unfolded(chart)) return std::nullopt;
  const uv::Chart rigid = std::move(chart);
  chart = conformal;
  if (const auto trouble = uv::foldsOrOverlaps(chart)) return trouble;
  chart = nearestUnfolded(mesh, piece, conformal, rigid);
  return std::nullopt;
}

// Steps 1-3, and a seam cut to a fold (a corner squeezed past its neighbours) before the piece
// is given up to step 4.
std::optional<std::array<std::uint32_t, 2>> flattenPiece(const QuadMesh& mesh, uv::Piece& piece, uv::Chart& chart) {
  uv::cutToDisc(mesh, piece);
  for (int attempt = 0;; ++attempt) {
    const auto trouble = flattenCut(mesh, piece, chart);
    if (!trouble || (*trouble)[0] != (*trouble)[1] || attempt == kFoldCuts) return trouble;
    const auto& corners = chart.corners[(*trouble)[0]];
    std::uint32_t inner = ~0u;
    for (std::uint32_t c : corners)
      if (!chart.onBorder[c] && inner == ~0u) inner = c;
    if (inner == ~0u || !uv::cutTowards(mesh, piece, chart.meshVertex[inner])) return trouble;
  }
}

// Island scale to metres: the map's UV area made equal to the surface area.
void toMetres(const QuadMesh& mesh, const uv::Piece& piece, uv::Chart& chart) {
  double surface = 0, flat = 0;
  for (std::size_t i = 0; i < piece.quads.size(); ++i) {
    const auto& q = mesh.quads[piece.quads[i]];
    const auto& c = chart.corners[i];
    for (int t = 0; t < 2; ++t) {
      const int b = t == 0 ? 1 : 2, d = t == 0 ? 2 : 3;
      surface += 0.5 * glm::length(glm::cross(glm::dvec3(mesh.positions[q[b]] - mesh.positions[q[0]]),
                                              glm::dvec3(mesh.positions[q[d]] - mesh.positions[q[0]])));
      const glm::dvec2 e1 = chart.uv[c[b]] - chart.uv[c[0]], e2 = chart.uv[c[d]] - chart.uv[c[0]];
      flat += 0.5 * std::abs(e1.x * e2.y - e1.y * e2.x);
    }
  }
  if (flat <= 0 || surface <= 0) return;
  const double s = std::sqrt(surface / flat);
  for (glm::dvec2& u : chart.uv) u *= s;
}

}  // namespace

UvLayout unwrapGroups(const QuadMesh& mesh, const std::vector<MergedGroup>& groups) {
  UvLayout layout;
  layout.quads.assign(mesh.quads.size(), {0, 0, 0, 0});
  struct Done {
    uv::Piece piece;
    uv::Chart chart;
    std::uint32_t group;
  };
  std::vector<Done> done;
  for (std::uint32_t g = 0; g < groups.size(); ++g) {
    std::vector<std::uint32_t> quads;
    for (std::uint32_t q = groups[g].firstQuad; q < groups[g].firstQuad + groups[g].quadCount && q < mesh.quads.size(); ++q)
      quads.push_back(q);
    std::deque<std::pair<uv::Piece, int>> pending;
    for (uv::Piece& p : uv::connectedPieces(mesh, quads)) pending.push_back({std::move(p), 0});
    while (!pending.empty()) {
      auto [piece, depth] = std::move(pending.front());
      pending.pop_front();
      uv::Piece cutPiece = piece;
      uv::Chart chart;
      const auto trouble = flattenPiece(mesh, cutPiece, chart);
      if (trouble && piece.quads.size() > 1) {  // a single convex quad cannot overlap itself
        ++layout.splits;
        for (uv::Piece& half : uv::splitPiece(mesh, piece, (*trouble)[0], (*trouble)[1])) pending.push_back({std::move(half), depth + 1});
        continue;
      }
      toMetres(mesh, cutPiece, chart);
      done.push_back({std::move(cutPiece), std::move(chart), g});
    }
  }
  std::vector<uv::PackItem> items(done.size());
  for (std::size_t i = 0; i < done.size(); ++i) items[i].uv = done[i].chart.uv;
  uv::packIslands(items);
  std::size_t grouped = 0;
  for (const auto& d : done) grouped += d.piece.quads.size();
  if (grouped < mesh.quads.size()) layout.uvs.assign(1, glm::vec2(0.0f));  // index 0: quads outside every group
  for (std::size_t i = 0; i < done.size(); ++i) {
    const std::uint32_t base = static_cast<std::uint32_t>(layout.uvs.size());
    for (const glm::dvec2& u : items[i].uv) layout.uvs.emplace_back(u);
    const uv::Piece& p = done[i].piece;
    for (std::size_t k = 0; k < p.quads.size(); ++k)
      for (int c = 0; c < 4; ++c) layout.quads[p.quads[k]][c] = base + done[i].chart.corners[k][c];
    layout.islands.push_back({done[i].group, std::uint32_t(p.quads.size()), p.extraCuts});
  }
  return layout;
}

UvDistortion measureUvDistortion(const QuadMesh& mesh, const UvLayout& layout) {
  struct Sample {
    double angle, area, weight;
  };
  std::vector<Sample> samples;
  UvDistortion d;
  double surface = 0, flat = 0;
  struct Map {
    glm::dmat2 j;
    double area;
  };
  std::vector<Map> maps;
  for (std::size_t q = 0; q < mesh.quads.size() && q < layout.quads.size(); ++q)
    for (int t = 0; t < 2; ++t) {
      const int corner[3] = {0, t == 0 ? 1 : 2, t == 0 ? 2 : 3};
      glm::dvec3 p[3];
      glm::dvec2 u[3];
      for (int k = 0; k < 3; ++k) {
        p[k] = glm::dvec3(mesh.positions[mesh.quads[q][corner[k]]]);
        u[k] = glm::dvec2(layout.uvs[layout.quads[q][corner[k]]]);
      }
      const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0], n = glm::cross(e1, e2);
      const double area = 0.5 * glm::length(n);
      if (area < 1e-14) {
        ++d.degenerate;
        continue;
      }
      const glm::dvec3 ax = glm::normalize(e1), ay = glm::normalize(glm::cross(n, e1));
      const glm::dmat2 x(glm::dot(e1, ax), glm::dot(e1, ay), glm::dot(e2, ax), glm::dot(e2, ay));
      const glm::dmat2 uvm(u[1] - u[0], u[2] - u[0]);
      const double uvArea = 0.5 * glm::determinant(uvm);
      if (uvArea <= 0) ++d.flipped;
      surface += area;
      flat += std::abs(uvArea);
      maps.push_back({uvm * glm::inverse(x), area});
    }
  if (maps.empty() || flat <= 0) return d;
  const double scale = std::sqrt(surface / flat);
  for (const Map& m : maps) {
    const glm::dmat2 j = m.j * scale;
    const double a = j[0][0], b = j[1][0], c = j[0][1], e = j[1][1];
    const double tr = a * a + b * b + c * c + e * e, det = std::abs(a * e - b * c);
    const double root = std::sqrt(std::max(0.0, tr * tr - 4 * det * det));
    const double s1 = std::sqrt((tr + root) / 2), s2 = std::sqrt(std::max(0.0, (tr - root) / 2));
    samples.push_back({s2 > 0 ? s1 / s2 : 1e30, s1 * s2, m.area});
  }
  auto percentile = [&](auto key, double at) {
    std::sort(samples.begin(), samples.end(), [&](const Sample& x, const Sample& y) { return key(x) < key(y); });
    double run = 0;
    for (const Sample& s : samples)
      if ((run += s.weight) >= at * surface) return key(s);
    return key(samples.back());
  };
  d.angleP95 = percentile([](const Sample& s) { return s.angle; }, 0.95);
  d.angleMax = samples.back().angle;  // sorted by angle just above
  d.areaP5 = percentile([](const Sample& s) { return s.area; }, 0.05);
  d.areaP95 = percentile([](const Sample& s) { return s.area; }, 0.95);
  return d;
}

namespace {

// The triangles' interiors overlap by more than `tol` on every axis of the six edge normals.
bool trianglesOverlap(const glm::dvec2 a[3], const glm::dvec2 b[3], double tol) {
  auto area = [](const glm::dvec2 t[3]) { return std::abs((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y)); };
  if (area(a) <= tol * tol || area(b) <= tol * tol) return false;  // no interior to overlap
  for (const glm::dvec2* t : {a, b})
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 e = t[(k + 1) % 3] - t[k];
      const glm::dvec2 n(-e.y, e.x);
      const double len = glm::length(n);
      if (len <= 0) continue;
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int s = 0; s < 2; ++s)
        for (int i = 0; i < 3; ++i) {
          const double p = glm::dot(s == 0 ? a[i] : b[i], n) / len;
          lo[s] = std::min(lo[s], p), hi[s] = std::max(hi[s], p);
        }
      if (hi[0] <= lo[1] + tol || hi[1] <= lo[0] + tol) return false;
    }
  return true;
}

}  // namespace

std::vector<std::array<std::uint32_t, 2>> overlappingUvTriangles(const std::vector<glm::vec2>& uvs,
                                                                 const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                                                 double tolerance, std::size_t limit) {
  std::vector<std::array<std::uint32_t, 2>> found;
  if (triangles.empty()) return found;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    for (std::uint32_t v : triangles[i]) {
      if (!std::isfinite(uvs[v].x) || !std::isfinite(uvs[v].y)) return {{i, i}};  // no place at all
      lo = glm::min(lo, glm::dvec2(uvs[v])), hi = glm::max(hi, glm::dvec2(uvs[v]));
    }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (extent <= 0) return found;
  const int cells = std::clamp(int(std::sqrt(double(triangles.size()))), 1, 1024);
  const double cell = extent / cells * (1 + 1e-9);
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(cells) * std::size_t(cells));
  std::vector<std::array<int, 4>> span(triangles.size());
  for (std::uint32_t i = 0; i < triangles.size(); ++i) {
    glm::dvec2 a(1e300), b(-1e300);
    for (std::uint32_t v : triangles[i]) a = glm::min(a, glm::dvec2(uvs[v])), b = glm::max(b, glm::dvec2(uvs[v]));
    span[i] = {std::min(int((a.x - lo.x) / cell), cells - 1), std::min(int((a.y - lo.y) / cell), cells - 1),
               std::min(int((b.x - lo.x) / cell), cells - 1), std::min(int((b.y - lo.y) / cell), cells - 1)};
    for (int y = span[i][1]; y <= span[i][3]; ++y)
      for (int x = span[i][0]; x <= span[i][2]; ++x) grid[std::size_t(y) * std::size_t(cells) + std::size_t(x)].push_back(i);
  }
  for (std::size_t c = 0; c < grid.size() && found.size() < limit; ++c) {
    const int cx = int(c % std::size_t(cells)), cy = int(c / std::size_t(cells));
    const auto& list = grid[c];
    for (std::size_t i = 0; i < list.size() && found.size() < limit; ++i)
      for (std::size_t j = i + 1; j < list.size() && found.size() < limit; ++j) {
        const std::uint32_t s = list[i], t = list[j];
        // Each pair once: in the first cell both spans share.
        if (cx != std::max(span[s][0], span[t][0]) || cy != std::max(span[s][1], span[t][1])) continue;
        glm::dvec2 a[3], b[3];
        for (int k = 0; k < 3; ++k) a[k] = glm::dvec2(uvs[triangles[s][k]]), b[k] = glm::dvec2(uvs[triangles[t][k]]);
        if (trianglesOverlap(a, b, tolerance)) found.push_back({s, t});
      }
  }
  return found;
}

}  // namespace bm
