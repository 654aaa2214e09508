// beastmaster validate [DIR|DOC.beast.json ...]: checks animal libraries (or single animal
// folders) and creature documents; prints every problem as "file: field: message".
#include <cstdio>
#include <map>
#include <string>

#include "app/cli/commands.h"
#include "engine/document.h"
#include "io/document_io.h"
#include "io/library.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

bool isUnder(const std::string& file, const fs::path& dir) {
  std::string d = dir.string();
  if (!d.empty() && d.back() == '/') d.pop_back();
  return file == d || (file.size() > d.size() && file.compare(0, d.size(), d) == 0 && file[d.size()] == '/');
}

struct Tally {
  int errors = 0;
  int warnings = 0;
  void count(const io::Problem& p) { (p.severity == io::Problem::Severity::Error ? errors : warnings)++; }
};

void printProblems(const io::Problems& ps, Tally& t) {
  for (const io::Problem& p : ps) {
    std::printf("  %s\n", p.str().c_str());
    t.count(p);
  }
}

}  // namespace

int runValidate(const Words& args) {
  std::vector<fs::path> dirs, docs;
  for (const std::string& a : args) {
    if (a == "-h" || a == "--help") {
      std::puts("usage: beastmaster validate [DIR|CREATURE.beast.json ...]\n"
                "Checks every animal under each library DIR (or the animal folder DIR itself) and each\n"
                "creature document; exit 0 when there is no error, 1 when there is any.");
      return 0;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "beastmaster validate: unknown option '%s' (try 'beastmaster validate --help')\n", a.c_str());
      return 2;
    }
    std::error_code ec;
    if (fs::is_regular_file(a, ec)) docs.emplace_back(a);
    else dirs.emplace_back(a);
  }
  bool defaulted = dirs.empty();
  if (defaulted) dirs = defaultLibraryDirs();
  if (dirs.empty() && docs.empty()) {
    std::fputs("beastmaster validate: no library folder given and none found (set BEASTMASTER_LIBRARY)\n", stderr);
    return 2;
  }

  Tally total;
  int okAnimals = 0, badAnimals = 0;
  io::LoadedLibrary lib = io::loadLibrary(dirs);
  std::vector<bool> used(lib.problems.size(), false);
  for (const auto& [id, dir] : lib.dirs) {
    io::Problems mine;
    for (size_t i = 0; i < lib.problems.size(); ++i)
      if (!used[i] && isUnder(lib.problems[i].file, dir)) {
        mine.push_back(lib.problems[i]);
        used[i] = true;
      }
    bool errors = io::hasErrors(mine);
    (errors ? badAnimals : okAnimals)++;
    if (mine.empty()) {
      std::printf("%s (%s): OK\n", id.c_str(), dir.string().c_str());
      continue;
    }
    std::printf("%s (%s): %s\n", id.c_str(), dir.string().c_str(), errors ? "INVALID" : "OK with warnings");
    printProblems(mine, total);
  }
  io::Problems rest;
  for (size_t i = 0; i < lib.problems.size(); ++i)
    if (!used[i]) rest.push_back(lib.problems[i]);
  if (!rest.empty()) {
    std::puts("library:");
    printProblems(rest, total);
  }

  int okDocs = 0, badDocs = 0;
  for (const fs::path& doc : docs) {
    io::LoadedDocument d = io::loadDocument(doc);
    io::Problems ps = d.problems;
    if (!io::hasErrors(ps)) {
      std::vector<fs::path> docDirs = defaulted ? defaultLibraryDirs() : dirs;
      docDirs.insert(docDirs.end(), d.libraryDirs.begin(), d.libraryDirs.end());
      io::LoadedLibrary docLib = io::loadLibrary(docDirs);
      for (const DocumentProblem& p : checkDocument(docLib.library, d.document))
        ps.push_back({io::Problem::Severity::Error, doc.string(), p.field, p.message});
    }
    bool errors = io::hasErrors(ps);
    (errors ? badDocs : okDocs)++;
    std::printf("%s: %s\n", doc.string().c_str(), errors ? "INVALID" : "OK");
    printProblems(ps, total);
  }

  std::printf("%d animal(s) checked: %d OK, %d invalid", okAnimals + badAnimals, okAnimals, badAnimals);
  if (!docs.empty()) std::printf("; %d document(s): %d OK, %d invalid", okDocs + badDocs, okDocs, badDocs);
  std::printf("; %d error(s), %d warning(s)\n", total.errors, total.warnings);
  return total.errors > 0 ? 1 : 0;
}

}  // namespace bm::app
