// libFuzzer target, end to end: a mutated creature document loaded (io/document_io.h), checked
// against the fixture animal's library, evaluated with the full skin stage as `assemble` does
// (engine/creature/evaluate.h, engine/skin/skin_stage.h) and welded for export. Every part is
// taken from the fixture animal whatever animal the input names, so seeds written for the
// shipped animals evaluate too, and the "library" entries are ignored (nothing else is read).
// Contract checked: a document that loads and passes checkDocument evaluates to a state.
#include <cstdio>
#include <cstdlib>

#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "tests/fuzz/fixture_animal.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  const Library& lib = fuzz::fixtureLibrary().library;
  const auto file = fuzz::writeInput(fuzz::scratchDir(), "fuzz.beast.json", data, size);
  io::LoadedDocument loaded = io::loadDocument(file);
  if (io::hasErrors(loaded.problems)) return 0;
  Document doc = std::move(loaded.document);
  for (PartPlacement& p : doc.parts) p.animal = "fixture_box";
  if (!checkDocument(lib, doc).empty()) return 0;

  Evaluation e = evaluate(lib, doc, {}, skinStage);
  if (!e.problems.empty() || !e.state) {
    std::fprintf(stderr, "bm fuzz: a checked document did not evaluate: %s\n",
                 e.problems.empty() ? "no state" : (e.problems.front().field + ": " + e.problems.front().message).c_str());
    std::abort();
  }
  MergedSurface welded = mergeCreature(*e.state);
  (void)welded;
  return 0;
}
