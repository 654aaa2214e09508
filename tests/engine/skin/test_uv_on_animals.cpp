// The UV unwrap (engine/skin/uv_unwrap.h) on the example creatures and every built-in animal:
// the invariants an artist painting on the export relies on, measured on the whole layout.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>

#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "engine/skin/uv_unwrap.h"
#include "io/document_io.h"
#include "io/library.h"
#include "io/png.h"
#include "io/part_tint.h"
#include <cstdlib>
#include <cmath>

using namespace bm;

namespace {
const Library& uvLib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

MergedSurface example(const char* name) {
  io::LoadedDocument ld = io::loadDocument(std::string(BM_ASSETS_DIR) + "/../examples/" + name + ".beast.json");
  REQUIRE(ld.problems.empty());
  Evaluation ev = evaluate(uvLib(), ld.document, {}, &skinStage);
  REQUIRE(ev.state);
  MergedSurface m = mergeCreature(*ev.state);
  REQUIRE(m.ok());
  return m;
}

std::vector<std::array<std::uint32_t, 3>> uvTriangles(const UvLayout& l) {
  std::vector<std::array<std::uint32_t, 3>> t;
  for (const auto& q : l.quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

// BM_UV_OUT=DIR: the layout as a picture, each island in its part's tint with its quad edges, for
// a person to look at.
void drawLayout(const std::string& name, const MergedSurface& m, const UvLayout& l) {
  const char* dir = std::getenv("BM_UV_OUT");
  if (!dir) return;
  constexpr int kSize = 1024;
  std::vector<std::uint8_t> rgba(std::size_t(kSize) * kSize * 4, 40);
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  auto px = [&](glm::vec2 u) { return glm::dvec2(u.x * kSize, (1 - u.y) * kSize); };
  for (std::size_t g = 0; g < m.groups.size(); ++g) {
    const auto t = io::partTint(g);
    for (std::uint32_t q = m.groups[g].firstQuad; q < m.groups[g].firstQuad + m.groups[g].quadCount; ++q)
      for (int h = 0; h < 2; ++h) {
        const glm::dvec2 a = px(l.uvs[l.quads[q][0]]), b = px(l.uvs[l.quads[q][h + 1]]), c = px(l.uvs[l.quads[q][h + 2]]);
        const int x0 = std::max(0, int(std::min({a.x, b.x, c.x}))), x1 = std::min(kSize - 1, int(std::max({a.x, b.x, c.x})));
        const int y0 = std::max(0, int(std::min({a.y, b.y, c.y}))), y1 = std::min(kSize - 1, int(std::max({a.y, b.y, c.y})));
        auto edge = [](glm::dvec2 p, glm::dvec2 q2, glm::dvec2 r) { return (q2.x - p.x) * (r.y - p.y) - (q2.y - p.y) * (r.x - p.x); };
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const double e0 = edge(a, b, p), e1 = edge(b, c, p), e2 = edge(c, a, p);
            if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))) continue;
            std::uint8_t* o = &rgba[(std::size_t(y) * kSize + std::size_t(x)) * 4];
            const bool twice = o[0] != 40 || o[1] != 40;
            for (int k = 0; k < 3; ++k) o[k] = twice ? (k == 0 ? 255 : 0) : std::uint8_t(255 * t[std::size_t(k)] * 0.8);
          }
      }
  }
  for (const auto& q : l.quads)
    for (int k = 0; k < 4; ++k) {
      const glm::dvec2 a = px(l.uvs[q[k]]), b = px(l.uvs[q[(k + 1) % 4]]);
      const int steps = int(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y))) + 1;
      for (int s = 0; s <= steps; ++s) {
        const glm::dvec2 p = a + (b - a) * (double(s) / steps);
        const int x = std::clamp(int(p.x), 0, kSize - 1), y = std::clamp(int(p.y), 0, kSize - 1);
        std::uint8_t* o = &rgba[(std::size_t(y) * kSize + std::size_t(x)) * 4];
        o[0] = o[1] = o[2] = 20;
      }
    }
  io::writePng(std::string(dir) + "/uv_" + name + ".png", kSize, kSize, rgba);
}

void checkLayout(const std::string& name, const MergedSurface& m, bool twice) {
  INFO(name);
  const auto start = std::chrono::steady_clock::now();
  const UvLayout l = unwrapGroups(m.mesh, m.groups);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(l.quads.size() == m.mesh.quads.size());
  drawLayout(name, m, l);
  for (const glm::vec2& u : l.uvs) {
    CHECK(u.x >= 0.0f);
    CHECK(u.x <= 1.0f);
    CHECK(u.y >= 0.0f);
    CHECK(u.y <= 1.0f);
  }
  const auto overlaps = overlappingUvTriangles(l.uvs, uvTriangles(l));
  CHECK(overlaps.empty());
  const UvDistortion d = measureUvDistortion(m.mesh, l);
  int cuts = 0;
  for (const UvIsland& i : l.islands) cuts += i.cuts;
  double fill = 0;  // of the unit square
  for (const auto& t : uvTriangles(l)) {
    const glm::vec2 a = l.uvs[t[0]], b = l.uvs[t[1]], c = l.uvs[t[2]];
    fill += 0.5 * double((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  }
  std::printf("%-18s %5zu quads %3zu islands %2d cuts %d splits | angle p95 %.2f max %.1f | area p5 %.2f p95 %.2f | flipped %d | fill %.2f | %.0f ms\n",
              name.c_str(), m.mesh.quads.size(), l.islands.size(), cuts, l.splits, d.angleP95, d.angleMax, d.areaP5,
              d.areaP95, d.flipped, fill, ms);
  // Bounds measured on these creatures (a ratchet: angle p95 1.13-1.38, area p5 0.86-0.94,
  // area p95 1.05-1.15 on cages of 3,700-6,400 quads), so a change that makes the unwrap worse
  // fails here.
  CHECK(d.flipped == 0);
  CHECK(d.angleP95 < 1.4);
  CHECK(d.areaP5 > 0.8);
  CHECK(d.areaP95 < 1.2);
  // Deterministic: the same surface gives the same layout, number for number.
  if (!twice) return;
  const UvLayout again = unwrapGroups(m.mesh, m.groups);
  CHECK(again.uvs == l.uvs);
  CHECK(again.quads == l.quads);
}
}  // namespace

// BM_UV_OUT=DIR writes each layout as DIR/uv_<name>.png.
TEST_CASE("UV islands of the example creatures and every animal do not overlap and keep shapes and sizes", "[uv][examples]") {
  for (const char* name : {"griffin", "long_necked_dog", "horse_on_cat_legs"}) checkLayout(name, example(name), true);
  for (const Animal& a : uvLib().animals) checkLayout(a.info.id, mergeAnimal(a), false);
}
