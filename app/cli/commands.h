// The command-line subcommands. Each takes the words after its name, prints its result to
// stdout, one clear line per failure to stderr, and returns the process exit code.
// None of them needs a display.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bm::app {

using Words = std::vector<std::string>;

int runValidate(const Words& args);
int runAnimals(const Words& args);
int runRender(const Words& args);
int runAssemble(const Words& args);
int runBuildAnimals(const Words& args);
int runNewCreature(const Words& args);
int runImport(const Words& args);
// Opens the editor window; returns 1 with one clear line when no display is available.
int runEditor(const Words& args);

// The library directories to search when none are given: BEASTMASTER_LIBRARY (colon-separated),
// else the shipped assets/animals next to the executable or in the source tree, plus the user's
// $XDG_DATA_HOME/beastmaster/animals when it exists.
std::vector<std::filesystem::path> defaultLibraryDirs();
// The user's own library, where `import` and the editor's File > Import animal write:
// $XDG_DATA_HOME/beastmaster/animals, else ~/.local/share/beastmaster/animals (empty without HOME).
std::filesystem::path userLibraryDir();

}  // namespace bm::app
