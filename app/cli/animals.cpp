// beastmaster animals [DIR...]: lists the animals of the libraries with the parts each has.
#include <algorithm>
#include <cstdio>
#include <string>

#include "app/cli/commands.h"
#include "io/library.h"

namespace bm::app {
namespace fs = std::filesystem;

int runAnimals(const Words& args) {
  std::vector<fs::path> dirs;
  for (const std::string& a : args) {
    if (a == "-h" || a == "--help") {
      std::puts("usage: beastmaster animals [DIR...]\n"
                "Lists every valid animal under each library DIR (or the animal folder DIR itself): id, name,\n"
                "stance and which of the 17 parts it has. 'beastmaster validate' explains what is left out.");
      return 0;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "beastmaster animals: unknown option '%s' (try 'beastmaster animals --help')\n", a.c_str());
      return 2;
    }
    dirs.emplace_back(a);
  }
  if (dirs.empty()) dirs = defaultLibraryDirs();
  if (dirs.empty()) {
    std::fputs("beastmaster animals: no library folder given and none found (set BEASTMASTER_LIBRARY)\n", stderr);
    return 2;
  }
  io::LoadedLibrary lib = io::loadLibrary(dirs);
  size_t idW = 2, nameW = 4;
  for (const Animal& a : lib.library.animals) {
    idW = std::max(idW, a.info.id.size());
    nameW = std::max(nameW, a.info.name.size());
  }
  std::printf("%-*s  %-*s  %-11s  parts\n", int(idW), "id", int(nameW), "name", "stance");
  for (const Animal& a : lib.library.animals) {
    std::string missing;
    int have = 0;
    for (Slot s : allSlots()) {
      if (a.part(s)) ++have;
      else missing += (missing.empty() ? "" : " ") + std::string(slotName(s));
    }
    std::printf("%-*s  %-*s  %-11s  %d/17%s%s\n", int(idW), a.info.id.c_str(), int(nameW), a.info.name.c_str(),
                std::string(stanceName(a.info.stance)).c_str(), have, missing.empty() ? "" : ", missing: ",
                missing.c_str());
  }
  if (lib.library.animals.empty()) std::puts("(no animals)");
  int errors = 0;
  for (const io::Problem& p : lib.problems) errors += p.severity == io::Problem::Severity::Error;
  if (errors > 0)
    std::fprintf(stderr, "beastmaster animals: %d problem(s) in the library; parts or animals with errors are not "
                         "listed (run 'beastmaster validate' for details)\n", errors);
  return 0;
}

}  // namespace bm::app
