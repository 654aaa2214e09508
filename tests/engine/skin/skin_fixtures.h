// Small synthetic skins and bones for the skin stage tests and benchmarks: open quad tubes
// from the quad kit and box-section bone rods.
#pragma once

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"
#include "engine/mesh.h"

namespace bm::test {

struct TubeSkin {
  QuadMesh mesh;
  std::vector<std::uint32_t> start, end;  // the open rings at z0 and z1 (ring convention order)
  std::vector<std::vector<std::uint32_t>> rings;
};

// An open tube along +Z from z0 to z1 with `rings` rings of `count` vertices, radius r.
inline TubeSkin tube(float z0, float z1, int rings, int count, float r, float x = 0, float y = 0) {
  TubeSkin t;
  std::vector<quad::RingFrame> frames;
  std::vector<quad::CrossSection> sections;
  for (int i = 0; i < rings; ++i) {
    quad::RingFrame f;
    f.centre = {x, y, z0 + (z1 - z0) * static_cast<float>(i) / static_cast<float>(rings - 1)};
    frames.push_back(f);
    quad::CrossSection s;
    s.halfWidth = s.halfHeight = r;
    sections.push_back(s);
  }
  const quad::Tube tb = quad::addTube(t.mesh, frames, sections, count);
  t.rings = tb.rings;
  t.start = tb.rings.front();
  t.end = tb.rings.back();
  return t;
}

// A closed rod of square section (half width h) along +Z from z0 to z1, split into `segments`
// segments so that parts of it can be moved separately.
inline TriMesh rod(float z0, float z1, float h, int segments = 1) {
  TriMesh m;
  for (int s = 0; s <= segments; ++s) {
    const float z = z0 + (z1 - z0) * static_cast<float>(s) / static_cast<float>(segments);
    m.positions.push_back({-h, -h, z});
    m.positions.push_back({h, -h, z});
    m.positions.push_back({h, h, z});
    m.positions.push_back({-h, h, z});
  }
  auto v = [](int s, int k) { return static_cast<std::uint32_t>(s * 4 + (k % 4)); };
  for (int s = 0; s < segments; ++s)
    for (int k = 0; k < 4; ++k) {
      m.triangles.push_back({v(s, k), v(s, k + 1), v(s + 1, k + 1)});
      m.triangles.push_back({v(s, k), v(s + 1, k + 1), v(s + 1, k)});
    }
  m.triangles.push_back({v(0, 0), v(0, 2), v(0, 1)});
  m.triangles.push_back({v(0, 0), v(0, 3), v(0, 2)});
  m.triangles.push_back({v(segments, 0), v(segments, 1), v(segments, 2)});
  m.triangles.push_back({v(segments, 0), v(segments, 2), v(segments, 3)});
  return m;
}

inline bool finite(const QuadMesh& m) {
  for (const auto& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

}  // namespace bm::test
