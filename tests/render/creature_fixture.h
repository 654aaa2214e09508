// A real creature for the picture tests: an example document from assets/examples (or an
// animal folder from assets/animals), loaded with its library and evaluated with the skin stage,
// its skin welded as `beastmaster render` draws it.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "engine/creature/evaluate.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"
#include "render/scene_renderer.h"

namespace bm::test {

struct EvaluatedCreature {
  std::unique_ptr<io::LoadedLibrary> library;
  Evaluation evaluation;
  MergedSurface welded;

  // The welded skin as one item, as `beastmaster render` draws it (before smoothing).
  render::DrawList drawList() const {
    render::DrawList l;
    l.skins.push_back({&welded.mesh});
    return l;
  }
  const MergedGroup* group(Slot s) const {
    for (const MergedGroup& g : welded.groups)
      if (g.name == slotName(s)) return &g;
    return nullptr;
  }
};

// `name`: "griffin" for assets/examples/griffin.beast.json.
inline EvaluatedCreature loadExample(const std::string& name) {
  const std::filesystem::path file = std::filesystem::path(BM_EXAMPLES_DIR) / (name + ".beast.json");
  io::LoadedDocument doc = io::loadDocument(file);
  REQUIRE(doc.problems.empty());
  EvaluatedCreature c;
  c.library = std::make_unique<io::LoadedLibrary>(io::loadLibrary(doc.libraryDirs));
  c.evaluation = evaluate(c.library->library, doc.document, {}, skinStage);
  REQUIRE(c.evaluation.state);
  c.welded = mergeCreature(*c.evaluation.state);
  REQUIRE(c.welded.ok());
  return c;
}

}  // namespace bm::test
