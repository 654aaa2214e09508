// The rig (issue 14): the joint hierarchy and the bone heat skin weights (engine/rig/) of the
// example creatures' welded cage and of the griffin's smooth surface at one and two levels, and
// the rigged glb's encoding. The weights' target: under one second for a whole creature.
// Run: build/tests/bench/bench_rig (BM_BUILD_BENCH=ON); the argument picks the creature.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/creature/evaluate.h"
#include "engine/rig/joints.h"
#include "engine/rig/skin_weights.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"
#include "io/rig_gltf.h"

using namespace bm;

namespace {

const char* const kExamples[] = {"griffin", "long_necked_dog", "horse_on_cat_legs"};

const Library& library() {
  static io::LoadedLibrary lib = io::loadLibrary({BM_ASSETS_DIR});
  return lib.library;
}

const CreatureState& example(int i) {
  static std::shared_ptr<const CreatureState> states[3];
  if (!states[i]) {
    io::LoadedDocument ld = io::loadDocument(std::string(BM_ASSETS_DIR) + "/../examples/" + kExamples[i] + ".beast.json");
    Evaluation ev = evaluate(library(), ld.document, {}, &skinStage);
    if (!ev.state) {
      std::fprintf(stderr, "bench_rig: %s does not evaluate\n", kExamples[i]);
      std::exit(1);
    }
    states[i] = ev.state;
  }
  return *states[i];
}

void BM_BuildRig(benchmark::State& s) {
  const CreatureState& st = example(int(s.range(0)));
  for (auto _ : s) benchmark::DoNotOptimize(buildRig(st));
  s.SetLabel(kExamples[s.range(0)] + std::string(", ") + std::to_string(buildRig(st).joints.size()) + " joints");
}

// The skin weights of the welded surface at `levels` smoothing levels (0: the cage), as the rigged
// export makes them: on the cage, carried through the levels (smoothSkinWeights); with `direct`,
// bone heat solved on the smooth surface itself, for comparison.
void weights(benchmark::State& s, int creature, int levels, bool direct = false) {
  const CreatureState& st = example(creature);
  const Rig rig = buildRig(st);
  ExportSurfaceOptions o;
  o.smoothLevels = levels;
  o.uvs = false;
  const MergedSurface cage = mergeCreature(st);
  const ExportSurface surface = exportSurface(cage, o);
  for (auto _ : s)
    benchmark::DoNotOptimize(direct ? computeSkinWeights(rig, surface.surface) : smoothSkinWeights(rig, cage, levels));
  s.SetLabel(kExamples[creature] + std::string(", ") + std::to_string(surface.surface.mesh.positions.size()) +
             " vertices, " + std::to_string(rig.joints.size()) + " joints");
}

void BM_SkinWeightsCage(benchmark::State& s) { weights(s, int(s.range(0)), 0); }
void BM_SkinWeightsSmooth(benchmark::State& s) { weights(s, 0, int(s.range(0))); }
void BM_SkinWeightsSmoothDirect(benchmark::State& s) { weights(s, 0, int(s.range(0)), true); }

void BM_EncodeRigGlb(benchmark::State& s) {
  const CreatureState& st = example(0);
  const ExportSurface surface = exportSurface(mergeCreature(st), {});
  std::string bytes, error;
  for (auto _ : s) benchmark::DoNotOptimize(io::encodeRigGlb(st, surface, {}, bytes, error));
  s.SetLabel("griffin, cage with UVs, " + std::to_string(bytes.size()) + " bytes");
}

}  // namespace

BENCHMARK(BM_BuildRig)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinWeightsCage)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinWeightsSmooth)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinWeightsSmoothDirect)->DenseRange(1, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeRigGlb)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
