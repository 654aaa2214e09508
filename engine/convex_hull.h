// The convex hull of points in a plane (Andrew's monotone chain): for packing UV islands
// (skin/uv_pack.cpp) and for the support polygon under a creature's feet (advice/balance.cpp).
#pragma once

#include <vector>

#include <glm/vec2.hpp>

namespace bm {

// (a - o) x (b - o): positive when o, a, b turn counter-clockwise.
double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b);

// Counter-clockwise, without repeated or collinear points; fewer than three distinct points come
// back as they are (sorted, repeats dropped). O(n log n).
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> points);

}  // namespace bm
