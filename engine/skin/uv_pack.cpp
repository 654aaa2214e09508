// Packing UV islands into the unit square (contract in uv_chart.h, method in uv_unwrap.h).
#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/common.hpp>

#include "engine/convex_hull.h"
#include "engine/skin/uv_chart.h"

namespace bm::uv {
namespace {

// Space between islands and around the square, in UV units: 4 texels of a 1024 texture, so a
// painted island can bleed past its edge (mip levels, dilation) without reaching its neighbour.
constexpr double kIslandGutter = 4.0 / 1024.0;
// Shelf widths tried, as multiples of the square root of the islands' total padded area.
constexpr int kShelfWidthTries = 24;
constexpr double kShelfWidthStep = 0.05;
// Rounds of packing and rescaling until the gutter, set in metres, is the one wanted in UV units.
constexpr int kGutterRounds = 3;

// Turns the item so its bounding box is smallest (a side of the box lies on a hull edge), lying
// wider than tall, its box's corner at the origin.
void orient(PackItem& item) {
  if (item.uv.empty()) return;
  const std::vector<glm::dvec2> hull = convexHull(item.uv);
  double bestArea = 1e300, bestAngle = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 e = hull[(i + 1) % hull.size()] - hull[i];
    const double angle = -std::atan2(e.y, e.x), c = std::cos(angle), s = std::sin(angle);
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec2& p : hull) {
      const glm::dvec2 r(c * p.x - s * p.y, s * p.x + c * p.y);
      lo = glm::min(lo, r), hi = glm::max(hi, r);
    }
    const double area = (hi.x - lo.x) * (hi.y - lo.y);
    if (area < bestArea * (1 - 1e-9)) bestArea = area, bestAngle = angle;
  }
  const double c = std::cos(bestAngle), s = std::sin(bestAngle);
  glm::dvec2 lo(1e300), hi(-1e300);
  for (glm::dvec2& p : item.uv) {
    p = {c * p.x - s * p.y, s * p.x + c * p.y};
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  const bool tall = hi.y - lo.y > hi.x - lo.x;
  for (glm::dvec2& p : item.uv) {
    p -= lo;
    if (tall) p = {hi.y - lo.y - p.y, p.x};  // a quarter turn, keeping the orientation
  }
}

struct Box {
  double w = 0, h = 0;
};

// Shelves of `width`, items in `order`; each item's corner, and the square side the layout needs.
double shelve(const std::vector<Box>& boxes, const std::vector<std::size_t>& order, double width, double gutter,
              std::vector<glm::dvec2>& at) {
  at.assign(boxes.size(), glm::dvec2(0.0));
  double x = gutter, y = gutter, shelf = 0, right = 0;
  for (std::size_t i : order) {
    if (x > gutter && x + boxes[i].w + gutter > width) {
      y += shelf + gutter;
      x = gutter;
      shelf = 0;
    }
    at[i] = {x, y};
    x += boxes[i].w + gutter;
    right = std::max(right, x);
    shelf = std::max(shelf, boxes[i].h);
  }
  return std::max(right, y + shelf + gutter);
}

}  // namespace

void packIslands(std::vector<PackItem>& items) {
  if (items.empty()) return;
  std::vector<Box> boxes(items.size());
  double area = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    orient(items[i]);
    for (const glm::dvec2& p : items[i].uv) boxes[i].w = std::max(boxes[i].w, p.x), boxes[i].h = std::max(boxes[i].h, p.y);
    area += boxes[i].w * boxes[i].h;
  }
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return boxes[a].h > boxes[b].h; });
  double scale = area > 0 ? 0.7 / std::sqrt(area) : 1.0;  // UV units per metre, first guess
  std::vector<glm::dvec2> at, bestAt;
  double side = 1;
  for (int round = 0; round < kGutterRounds; ++round) {
    const double gutter = kIslandGutter / scale;
    double padded = 0, widest = 0;
    for (const Box& b : boxes) padded += (b.w + gutter) * (b.h + gutter), widest = std::max(widest, b.w + 2 * gutter);
    double best = 1e300;
    for (int k = 0; k < kShelfWidthTries; ++k) {
      const double width = std::max(widest, std::sqrt(padded) * (1.0 + kShelfWidthStep * k));
      const double s = shelve(boxes, order, width, gutter, at);
      if (s < best) best = s, bestAt = at;
    }
    side = best > 0 ? best : 1.0;
    scale = 1.0 / side;
  }
  for (std::size_t i = 0; i < items.size(); ++i)
    for (glm::dvec2& p : items[i].uv) p = glm::clamp((p + bestAt[i]) / side, 0.0, 1.0);
}

}  // namespace bm::uv
