// Bone-stage cost of each connection kind and of a whole 16-connection creature, on the shipped
// animals. Run: build/tests/bench/bench_connect (BM_BUILD_BENCH=ON).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "engine/creature/evaluate.h"
#include "engine/skin/skin_stage.h"
#include "io/library.h"

using namespace bm;

namespace {

const Library& library() {
  static io::LoadedLibrary lib = io::loadLibrary({BM_ASSETS_DIR});
  if (lib.library.animals.empty()) {
    std::fprintf(stderr, "bench_connect: no animals under %s\n", BM_ASSETS_DIR);
    std::exit(1);
  }
  return lib.library;
}

std::string animal(int i) {
  const auto& a = library().animals;
  return a[static_cast<size_t>(i) % a.size()].info.id;
}

// Every part of one animal, each connecting to its proximal neighbour, moved a little so that
// every rule has work to do (or, not `moved`, connected where it sits).
Document wholeCreature(const std::string& id, bool moved = true) {
  Document d;
  for (Slot s : allSlots()) {
    if (!library().part(id, s)) continue;
    PartPlacement p{s, id};
    if (s != Slot::Chest && moved) p.translate = {0.0f, -0.02f, 0.03f};
    d.parts.push_back(p);
  }
  const Slot order[] = {Slot::Neck, Slot::Head, Slot::Abdomen, Slot::Tail, Slot::LtUpperArm, Slot::RtUpperArm,
                        Slot::LtForearm, Slot::RtForearm, Slot::LtManus, Slot::RtManus, Slot::LtThigh,
                        Slot::RtThigh, Slot::LtLowerLeg, Slot::RtLowerLeg, Slot::LtPes, Slot::RtPes};
  for (Slot s : order) {
    auto prox = proximalSlot(s);
    if (!prox || !d.find(s) || !d.find(*prox)) continue;
    d.connections.push_back({s, *prox});
  }
  return d;
}

Document single(Slot out, const std::string& outAnimal, const std::string& inAnimal) {
  Document d;
  Slot in = *proximalSlot(out);
  d.parts.push_back({in, inAnimal});
  PartPlacement p{out, outAnimal};
  p.translate = {0.0f, -0.03f, 0.05f};
  d.parts.push_back(p);
  d.connections.push_back({out, in});
  return d;
}

void runDoc(benchmark::State& state, const Document& d, SkinStage skin = nullptr) {
  const Library& lib = library();
  for (auto _ : state) {
    Evaluation ev = evaluate(lib, d, {}, skin);
    if (!ev.state) state.SkipWithError("document did not evaluate");
    benchmark::DoNotOptimize(ev.state.get());
  }
}

void BM_LimbStretch(benchmark::State& s) { runDoc(s, single(Slot::LtForearm, animal(0), animal(1))); }
void BM_ScapulaToHumerus(benchmark::State& s) {
  Document d;
  d.parts = {{Slot::LtUpperArm, animal(1)}, {Slot::Chest, animal(0)}};
  d.parts[0].translate = {0.03f, 0, 0};
  d.connections = {{Slot::Chest, Slot::LtUpperArm}};
  runDoc(s, d);
}
void BM_VertebraCurve(benchmark::State& s) { runDoc(s, single(Slot::Neck, animal(0), animal(1))); }
void BM_PelvisToThigh(benchmark::State& s) {
  Document d;
  d.parts = {{Slot::LtThigh, animal(1)}, {Slot::Abdomen, animal(0)}};
  d.parts[0].translate = {0.03f, 0, 0};
  d.connections = {{Slot::Abdomen, Slot::LtThigh}};
  runDoc(s, d);
}
void BM_ManusSpecialCase(benchmark::State& s) { runDoc(s, single(Slot::LtManus, animal(0), animal(1))); }

void BM_NeckWithSkin(benchmark::State& s) { runDoc(s, single(Slot::Neck, animal(0), animal(1)), &skinStage); }
void BM_ForearmWithSkin(benchmark::State& s) { runDoc(s, single(Slot::LtForearm, animal(0), animal(1)), &skinStage); }

// An edit of the last connection only: the cache re-runs one connection.
void BM_WholeCreatureCachedEdit(benchmark::State& state) {
  const Library& lib = library();
  Document d = wholeCreature(library().find("dog") ? "dog" : animal(0));
  Evaluator e(&skinStageInteractive);
  e.evaluate(lib, d);
  float y = 0;
  for (auto _ : state) {
    y += 0.001f;
    d.find(Slot::RtPes)->translate.y = -0.02f + (y - int(y * 10) / 10.0f);
    Evaluation ev = e.evaluate(lib, d);
    benchmark::DoNotOptimize(ev.state.get());
  }
}

}  // namespace

BENCHMARK(BM_LimbStretch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScapulaToHumerus)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VertebraCurve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PelvisToThigh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ManusSpecialCase)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeckWithSkin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForearmWithSkin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeCreatureCachedEdit)->Unit(benchmark::kMillisecond);
// BM_BENCH_DIGEST=1: instead of the benchmarks, for each animal moved as the benchmarks move it
// and connected where it sits, a digest of every skin position and the enclosure's rounds after
// the whole creature's full skin stage (stdout: compare two
// builds for the same result bit for bit), and the CPU time of its first and second evaluation
// in this process (stderr: the first finds no skins closed before).
static void printDigests() {
  for (int moved = 1; moved >= 0; --moved)
  for (const Animal& a : library().animals) {
    const std::clock_t c0 = std::clock();
    const Evaluation ev = evaluate(library(), wholeCreature(a.info.id, moved), {}, &skinStage);
    const std::clock_t c1 = std::clock();
    evaluate(library(), wholeCreature(a.info.id, moved), {}, &skinStage);
    const std::clock_t c2 = std::clock();
    std::fprintf(stderr, "%s first %.0f ms CPU, second %.0f ms\n", a.info.id.c_str(), 1000.0 * double(c1 - c0) / CLOCKS_PER_SEC,
                 1000.0 * double(c2 - c1) / CLOCKS_PER_SEC);
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    auto mix = [&h](const void* data, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ull;
    };
    for (Slot s : allPartSlots())
      if (const PartState* p = ev.state->part(s)) mix(p->skin.positions.data(), p->skin.positions.size() * sizeof(glm::vec3));
    int outside = 0, rounds = 0, mostRounds = 0;
    for (const ConnectionStats& c : ev.state->connections) {
      outside += c.skin.boneVerticesOutside;
      rounds += c.skin.encloseRounds;
      mostRounds = std::max(mostRounds, c.skin.encloseRounds);
      mix(&c.skin.encloseRounds, sizeof c.skin.encloseRounds);
    }
    std::printf("%s%s %016llx outsideWhenRun %d rounds %d (at most %d)\n", a.info.id.c_str(), moved ? "" : " where it sits",
                static_cast<unsigned long long>(h), outside, rounds, mostRounds);
  }
}

// Whole creatures for every shipped animal, by name: bones only, with the full skin stage (as
// the command line runs it) and with the interactive skin stage (as the editor runs it); their
// CPU time is the process's (every thread's: the skin stage runs parallel loops).
int main(int argc, char** argv) {
  if (std::getenv("BM_BENCH_DIGEST")) {
    printDigests();
    return 0;
  }
  for (const Animal& a : library().animals) {
    const std::string id = a.info.id;
    benchmark::RegisterBenchmark(("WholeCreature/bones/" + id).c_str(),
                                 [id](benchmark::State& s) { runDoc(s, wholeCreature(id)); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("WholeCreature/skin/" + id).c_str(),
                                 [id](benchmark::State& s) { runDoc(s, wholeCreature(id), &skinStage); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("WholeCreature/interactive/" + id).c_str(),
                                 [id](benchmark::State& s) { runDoc(s, wholeCreature(id), &skinStageInteractive); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
