// How cost grows with resolution (issue 5, Figures): the built-in dog at --subdivide 0, 1 and 2
// (engine/skin/subdivide.h). A whole creature (every part connected to its proximal neighbour,
// skin stage on), each skin stage of one connection (neck -> chest: follow, seam alignment,
// smoothing, with the skin stage's own options), and the subdivision itself.
// Run: build/tests/bench/bench_subdivide (BM_BUILD_BENCH=ON); the argument is the level.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "engine/creature/evaluate.h"
#include "engine/skin/seam.h"
#include "engine/skin/skin_follow.h"
#include "engine/skin/skin_stage.h"
#include "engine/skin/smooth.h"
#include "engine/skin/subdivide.h"
#include "io/library.h"

using namespace bm;

namespace {

const Library& dogOnly() {
  static const Library lib = [] {
    static io::LoadedLibrary all = io::loadLibrary({BM_ASSETS_DIR});
    Library l;
    if (const Animal* dog = all.library.find("dog")) l.animals.push_back(*dog);
    if (l.animals.empty()) {
      std::fprintf(stderr, "bench_subdivide: no dog under %s\n", BM_ASSETS_DIR);
      std::exit(1);
    }
    return l;
  }();
  return lib;
}

const Library& dog(int level) {
  static std::array<Library, 3> libs = {dogOnly(), subdividedLibrary(dogOnly(), 1), subdividedLibrary(dogOnly(), 2)};
  return libs[static_cast<std::size_t>(level)];
}

double skinVertices(const Library& lib) {
  double n = 0;
  for (const auto& p : lib.animals[0].parts) n += static_cast<double>(p->skin.positions.size());
  return n;
}

Document wholeDog() {
  Document d;
  for (Slot s : allSlots()) {
    if (!dogOnly().part("dog", s)) continue;
    PartPlacement p{s, "dog"};
    if (s != Slot::Chest) p.translate = {0.0f, -0.02f, 0.03f};
    d.parts.push_back(p);
  }
  const Slot order[] = {Slot::Neck, Slot::Head, Slot::Abdomen, Slot::Tail, Slot::LtUpperArm, Slot::RtUpperArm,
                        Slot::LtForearm, Slot::RtForearm, Slot::LtManus, Slot::RtManus, Slot::LtThigh,
                        Slot::RtThigh, Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes, Slot::RtPes};
  for (Slot s : order)
    if (d.find(s) && d.find(*proximalSlot(s))) d.connections.push_back({s, *proximalSlot(s)});
  return d;
}

void BM_SubdivideDog(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(subdividedLibrary(dogOnly(), level));
  state.counters["vertices"] = skinVertices(dog(level));
}

// The whole creature, bones and skin; the counters are the skin stages' own wall-clock timers
// summed over the 16 connections (one evaluation's worth, averaged over the iterations).
void BM_WholeDogWithSkin(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  const Library& lib = dog(level);
  const Document d = wholeDog();
  double follow = 0, extrude = 0, seam = 0, smooth = 0;
  for (auto _ : state) {
    Evaluation ev = evaluate(lib, d, {}, &skinStage);
    if (!ev.state) {
      state.SkipWithError("document did not evaluate");
      break;
    }
    for (const ConnectionStats& c : ev.state->connections) {
      if (!c.skin.problems.empty()) state.SkipWithError(c.skin.problems.front().c_str());
      follow += c.skin.followMs;
      extrude += c.skin.extrudeMs;
      seam += c.skin.seamMs;
      smooth += c.skin.smoothMs;
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["vertices"] = skinVertices(lib);
  state.counters["followMs"] = follow / n;
  state.counters["extrudeMs"] = extrude / n;
  state.counters["seamMs"] = seam / n;
  state.counters["smoothMs"] = smooth / n;
}

// One connection, neck -> chest, set up as the skin stage sees it: the neck's bones before and
// after the bone stage, the neck skin as placed.
struct NeckChest {
  std::shared_ptr<const CreatureState> placed, connected;
  const PartState* neckBefore = nullptr;
  const PartState* neckAfter = nullptr;
  const PartState* chest = nullptr;
  const Border* neckBorder = nullptr;
  const Border* chestBorder = nullptr;
  std::vector<const TriMesh*> ref, cur;
};

const NeckChest& neckChest(int level) {
  static std::array<NeckChest, 3> cache;
  static std::array<bool, 3> built{};
  NeckChest& s = cache[static_cast<std::size_t>(level)];
  if (built[static_cast<std::size_t>(level)]) return s;
  built[static_cast<std::size_t>(level)] = true;
  const Library& lib = dog(level);
  Document d;
  d.parts = {{Slot::Chest, "dog"}, {Slot::Neck, "dog"}};
  d.parts[1].translate = {0.0f, -0.03f, 0.05f};
  Document placedDoc = d;
  d.connections = {{Slot::Neck, Slot::Chest}};
  s.placed = evaluate(lib, placedDoc).state;
  s.connected = evaluate(lib, d).state;
  if (!s.placed || !s.connected) {
    std::fprintf(stderr, "bench_subdivide: neck -> chest did not evaluate\n");
    std::exit(1);
  }
  s.neckBefore = s.placed->part(Slot::Neck);
  s.neckAfter = s.connected->part(Slot::Neck);
  s.chest = s.connected->part(Slot::Chest);
  s.neckBorder = s.neckAfter->findBorder(Slot::Chest);
  s.chestBorder = s.chest->findBorder(Slot::Neck);
  for (const BoneState& b : s.neckAfter->bones)
    for (const BoneState& r : s.neckBefore->bones)
      if (r.id == b.id && !b.inserted && r.mesh.positions.size() == b.mesh.positions.size()) {
        s.ref.push_back(&r.mesh);
        s.cur.push_back(&b.mesh);
      }
  return s;
}

std::vector<std::uint32_t> bordersExcept(const PartState& p, Slot keepOpen) {
  std::vector<std::uint32_t> v;
  for (const Border& b : p.borders)
    if (b.neighbour != keepOpen) v.insert(v.end(), b.loop.begin(), b.loop.end());
  return v;
}

void BM_NeckFollow(benchmark::State& state) {
  const NeckChest& s = neckChest(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    QuadMesh skin = s.neckBefore->skin;
    benchmark::DoNotOptimize(followBones(skin, s.ref, s.cur));
  }
  state.counters["vertices"] = static_cast<double>(s.neckBefore->skin.positions.size());
}

void BM_NeckSeam(benchmark::State& state) {
  const NeckChest& s = neckChest(static_cast<int>(state.range(0)));
  QuadMesh followed = s.neckBefore->skin;
  followBones(followed, s.ref, s.cur);
  for (auto _ : state) {
    QuadMesh skin = followed;
    SeamPairing p;
    benchmark::DoNotOptimize(alignSeam(skin, s.neckBorder->loop, s.chest->skin, s.chestBorder->loop, &p));
  }
  state.counters["vertices"] = static_cast<double>(s.neckBorder->loop.size());
}

void BM_NeckSmooth(benchmark::State& state) {
  const NeckChest& s = neckChest(static_cast<int>(state.range(0)));
  QuadMesh aligned = s.neckBefore->skin;
  followBones(aligned, s.ref, s.cur);
  SeamPairing pairing;
  alignSeam(aligned, s.neckBorder->loop, s.chest->skin, s.chestBorder->loop, &pairing);
  const std::vector<std::uint32_t> lockedOut = bordersExcept(*s.neckAfter, Slot::Chest);
  const std::vector<std::uint32_t> lockedIn = bordersExcept(*s.chest, Slot::Neck);
  const SmoothOptions o = SkinStageOptions{}.smooth;  // as the creature runs it (volume measured)
  for (auto _ : state) {
    QuadMesh a = aligned, b = s.chest->skin;
    benchmark::DoNotOptimize(smoothSeam(a, b, pairing, lockedOut, lockedIn, o));
  }
  state.counters["vertices"] = static_cast<double>(aligned.positions.size() + s.chest->skin.positions.size());
}

}  // namespace

BENCHMARK(BM_SubdivideDog)->DenseRange(1, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeDogWithSkin)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeckFollow)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeckSeam)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeckSmooth)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
