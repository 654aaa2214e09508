// Google Benchmark of the skin stages (thesis 4.5) at three resolutions: an out tube and an in
// tube of ~n/2 vertices each (n = 400, 1600, 6400 in total), rings of 16-64 vertices, bones as
// segmented rods. Run: build/tests/bench/bench_skin; figures in docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "engine/skin/extrude.h"
#include "engine/skin/merge.h"
#include "engine/skin/seam.h"
#include "engine/skin/skin_follow.h"
#include "engine/skin/smooth.h"
#include "tests/engine/skin/skin_fixtures.h"

using namespace bm;

namespace {

// Total vertex count n split over two tubes of K-vertex rings: K = 16 for 400, 32 for 1600,
// 64 for 6400, so each tube has n / (2K) rings.
struct Setup {
  test::TubeSkin out, in;
  std::vector<TriMesh> bones, moved;
};
Setup setup(int n) {
  const int K = n <= 400 ? 16 : (n <= 1600 ? 32 : 64);
  const int rings = n / (2 * K);
  Setup s;
  s.out = test::tube(0, 1, rings, K, 0.2f);
  s.in = test::tube(1, 2, rings, K, 0.2f);
  for (int b = 0; b < 4; ++b) {
    s.bones.push_back(test::rod(0.25f * b, 0.25f * (b + 1), 0.04f, 4));
    s.moved.push_back(s.bones.back());
    for (auto& p : s.moved.back().positions) p += glm::vec3(0.02f * p.z * p.z, 0.01f * b, 0.1f * p.z);
  }
  return s;
}

std::vector<const TriMesh*> ptrs(const std::vector<TriMesh>& v) {
  std::vector<const TriMesh*> p;
  for (const auto& m : v) p.push_back(&m);
  return p;
}

void BM_SkinFollow(benchmark::State& state) {
  const Setup s = setup(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    QuadMesh skin = s.out.mesh;
    benchmark::DoNotOptimize(followBones(skin, ptrs(s.bones), ptrs(s.moved)));
  }
  state.counters["vertices"] = static_cast<double>(s.out.mesh.positions.size());
}

void BM_SeamAlign(benchmark::State& state) {
  Setup s = setup(static_cast<int>(state.range(0)));
  for (std::uint32_t v : s.out.end) s.out.mesh.positions[v] += glm::vec3(0.01f, 0.0f, -0.02f);
  for (auto _ : state) {
    QuadMesh skin = s.out.mesh;
    SeamPairing p;
    benchmark::DoNotOptimize(alignSeam(skin, s.out.end, s.in.mesh, s.in.start, &p));
  }
  state.counters["vertices"] = static_cast<double>(s.out.end.size());
}

void BM_Smooth(benchmark::State& state) {
  Setup s = setup(static_cast<int>(state.range(0)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> noise(-0.01f, 0.01f);
  for (auto& p : s.out.mesh.positions) p += glm::vec3(noise(rng), noise(rng), noise(rng));
  SeamPairing pairing;
  alignSeam(s.out.mesh, s.out.end, s.in.mesh, s.in.start, &pairing);
  SmoothOptions o;
  o.measureVolume = false;  // a report extra, not part of the stage
  for (auto _ : state) {
    QuadMesh a = s.out.mesh, b = s.in.mesh;
    benchmark::DoNotOptimize(smoothSeam(a, b, pairing, s.out.start, s.in.end, o));
  }
  state.counters["vertices"] = static_cast<double>(s.out.mesh.positions.size() + s.in.mesh.positions.size());
}

void BM_Extrude(benchmark::State& state) {
  const Setup s = setup(static_cast<int>(state.range(0)));
  ExtrudeOptions o;
  o.inCentre = {0.1f, 0.0f, 1.6f};
  o.inNormal = glm::normalize(glm::vec3(-0.2f, 0, -1));
  const std::vector<glm::vec3> curve{{0, 0, 1}, {0.05f, 0, 1.3f}, {0.1f, 0, 1.7f}};
  for (auto _ : state) {
    QuadMesh skin = s.out.mesh;
    benchmark::DoNotOptimize(extrudeBorder(skin, s.out.end, curve, o));
  }
  state.counters["vertices"] = static_cast<double>(s.out.mesh.positions.size());
}

void BM_Merge(benchmark::State& state) {
  const Setup s = setup(static_cast<int>(state.range(0)));
  std::vector<Weld> welds;
  appendWelds(welds, 0, 1, pairBorders(s.out.mesh, s.out.end, s.in.mesh, s.in.start).pairs);
  for (auto _ : state) benchmark::DoNotOptimize(mergeParts({{"out", &s.out.mesh}, {"in", &s.in.mesh}}, welds));
  state.counters["vertices"] = static_cast<double>(s.out.mesh.positions.size() + s.in.mesh.positions.size());
}

}  // namespace

BENCHMARK(BM_SkinFollow)->Arg(400)->Arg(1600)->Arg(6400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeamAlign)->Arg(400)->Arg(1600)->Arg(6400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth)->Arg(400)->Arg(1600)->Arg(6400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Extrude)->Arg(400)->Arg(1600)->Arg(6400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Merge)->Arg(400)->Arg(1600)->Arg(6400)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
