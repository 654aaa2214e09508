#include "render/line_art.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace bm::render {

namespace {

constexpr float kJumpOverSlope = 2.0f;

// Half the width of the line each pixel carries (0: none), from its pairs with the right and
// lower neighbours; each edge is marked once, on its nearer side.
std::vector<float> lineRadii(const SurfaceBuffer& b, const LineArtStyle& s) {
  const int w = b.width, h = b.height;
  std::vector<float> radius(std::size_t(w) * std::size_t(h), 0.0f);
  const float creaseCos = std::cos(glm::radians(s.creaseDegrees));
  auto mark = [&](std::size_t i, float width) { radius[i] = std::max(radius[i], 0.5f * width); };
  auto same = [&](std::size_t a, std::size_t c) {
    return b.kind[c] == 1 && glm::dot(b.normal[a], b.normal[c]) >= creaseCos;
  };
  // p and q neighbours, `before` the pixel on p's far side and `after` on q's (or p and q at the
  // border): a crease needs a surface on each side, not one pixel of another surface showing
  // through (where two sheets nearly touch, the nearer alternates from pixel to pixel).
  auto pair = [&](std::size_t p, std::size_t q, std::size_t before, std::size_t after) {
    const bool sp = b.kind[p] == 1, sq = b.kind[q] == 1;
    if (sp != sq) return mark(sp ? p : q, s.outline);
    if (!sp) return;
    const float dp = b.depth[p], dq = b.depth[q], jump = std::abs(dp - dq);
    const std::size_t nearer = dp <= dq ? p : q;
    // A jump, not a steep slope: steeper than kContourSlope, and kJumpOverSlope times the steps on
    // either side of it (a surface seen at a grazing angle steps evenly).
    const float slopeP = b.kind[before] == 1 ? std::abs(dp - b.depth[before]) : 0.0f;
    const float slopeQ = b.kind[after] == 1 ? std::abs(dq - b.depth[after]) : 0.0f;
    if (jump > kContourSlope * b.pixelAt(std::min(dp, dq)) && jump > kJumpOverSlope * std::max(slopeP, slopeQ))
      return mark(nearer, s.contour);
    if (glm::dot(b.normal[p], b.normal[q]) < creaseCos && same(p, before) && same(q, after)) mark(nearer, s.crease);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x), row = std::size_t(w);
      if (x + 1 < w) pair(i, i + 1, x > 0 ? i - 1 : i, x + 2 < w ? i + 2 : i + 1);
      if (y + 1 < h) pair(i, i + row, y > 0 ? i - row : i, y + 2 < h ? i + 2 * row : i + row);
    }
  return radius;
}

}  // namespace

std::vector<float> lineArtInk(const SurfaceBuffer& b, const LineArtStyle& s) {
  const int w = b.width, h = b.height;
  std::vector<float> ink(std::size_t(w) * std::size_t(h), 0.0f);
  if (w <= 0 || h <= 0 || b.kind.size() != ink.size()) return ink;
  const std::vector<float> radius = lineRadii(b, s);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (b.kind[i] == 2) ink[i] = 1.0f;
      const float r = radius[i];
      if (r <= 0) continue;
      // A round dab of radius r, its rim one pixel soft.
      const int reach = int(std::ceil(r + 0.5f));
      for (int dy = -reach; dy <= reach; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        for (int dx = -reach; dx <= reach; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          const float cover = std::clamp(r + 0.5f - std::sqrt(float(dx * dx + dy * dy)), 0.0f, 1.0f);
          float& v = ink[std::size_t(yy) * std::size_t(w) + std::size_t(xx)];
          v = std::max(v, cover);
        }
      }
    }
  return ink;
}

}  // namespace bm::render
