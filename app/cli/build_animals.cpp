// beastmaster build-animals [SPEC...] --out DIR: builds each built-in animal from its
// specimen.json (default: every assets/animals/*/specimen.json) and writes the animal folder
// DIR/<id>/ via io::writeAnimal, with the specimen.json beside what was built from it.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "engine/builder/build_animal.h"
#include "io/library.h"
#include "io/specimen_io.h"

namespace bm::app {
namespace fs = std::filesystem;

int runBuildAnimals(const Words& args) {
  std::vector<fs::path> specs;
  fs::path out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::puts("usage: beastmaster build-animals [SPEC.json ...] --out DIR\n"
                "Builds each animal from its specimen.json (default: every assets/animals/*/specimen.json)\n"
                "and writes DIR/<id>/ (animal.json, <Slot>.glb + <Slot>.json, specimen.json).");
      return 0;
    }
    if (a == "--out") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "beastmaster build-animals: --out needs a directory\n");
        return 2;
      }
      out = args[++i];
      continue;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "beastmaster build-animals: unknown option '%s' (try 'beastmaster build-animals --help')\n", a.c_str());
      return 2;
    }
    specs.emplace_back(a);
  }
  if (specs.empty()) {
    fs::path lib = fs::path(BM_SOURCE_DIR) / "assets" / "animals";
    std::error_code ec;
    if (fs::is_directory(lib, ec))
      for (const auto& e : fs::directory_iterator(lib, ec))
        if (fs::is_regular_file(e.path() / "specimen.json")) specs.push_back(e.path() / "specimen.json");
    std::sort(specs.begin(), specs.end());
    if (specs.empty()) {
      std::fprintf(stderr, "beastmaster build-animals: no specimen.json under %s\n", lib.string().c_str());
      return 1;
    }
  }
  if (out.empty()) out = fs::path(BM_SOURCE_DIR) / "assets" / "animals";
  int failures = 0;
  for (const fs::path& spec : specs) {
    io::SpecimenReadResult r = io::readSpecimen(spec);
    for (const io::Problem& p : r.problems) std::fprintf(stderr, "%s\n", p.str().c_str());
    if (!r.specimen) {
      ++failures;
      continue;
    }
    // Build from the specimen as it will be written (numbers rounded as specimen.json keeps
    // them), so rebuilding from the written file gives the same bytes.
    const io::SpecimenReadResult normal = io::parseSpecimen(io::specimenToJson(*r.specimen), spec.string());
    if (!normal.specimen) {
      std::fprintf(stderr, "%s: the specimen does not survive writing\n", spec.string().c_str());
      ++failures;
      continue;
    }
    r.specimen = normal.specimen;
    builder::BuildStats stats;
    const Animal animal = builder::buildAnimal(*r.specimen, &stats);
    const fs::path dir = out / r.specimen->id;
    io::WriteResult w = io::writeAnimal(animal, dir, r.specimen->measurementsJson);
    if (w) w = io::writeSpecimen(*r.specimen, dir / "specimen.json");
    if (!w) {
      std::fprintf(stderr, "beastmaster build-animals: %s\n", w.error.c_str());
      ++failures;
      continue;
    }
    std::printf("%s: %d parts, %d skin quads, %d bone triangles -> %s\n", r.specimen->id.c_str(), stats.parts,
                stats.skinQuads, stats.boneTriangles, dir.string().c_str());
    if (!stats.clampedBones.empty()) {
      // Not fatal (the parts are valid), but the specimen's layout put these bones across a cut
      // or beyond the skin's reach, and the builder had to move them to fit.
      std::string list;
      for (const std::string& b : stats.clampedBones) list += (list.empty() ? "" : ", ") + b;
      std::fprintf(stderr, "%s: warning: bones moved to fit the parts (%s)\n", spec.string().c_str(), list.c_str());
    }
  }
  return failures ? 1 : 0;
}

}  // namespace bm::app
