// What the typed-path file dialogs need (there is no native file dialog in our packages): the
// folder a typed path points into with its sub-folders and matching files, the path that will
// really be written (extension added, made absolute), and where the example creatures live so
// that File > Open starts there for a newcomer.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bm::app {

struct FolderListing {
  std::filesystem::path folder;                // absolute, normalised
  std::vector<std::filesystem::path> folders;  // sub-folder names, sorted, hidden ones left out
  std::vector<std::filesystem::path> files;    // names ending in the extension, sorted
  std::string error;                           // the folder cannot be read (lists are empty)
};

// The folder `typed` names (itself when it is a folder, else its parent; the current folder when
// that is empty) and what is in it; `extension` may list several, separated by '|' (".glb|.gltf").
// Never throws.
FolderListing listFolder(const std::filesystem::path& typed, const std::string& extension);

// `typed` with `extension` (".beast.json", ".obj", ...) appended unless its name already ends in
// it (for ".beast.json", any ".json" name is kept as typed). Empty and folder paths are returned
// unchanged.
std::filesystem::path withExtension(const std::filesystem::path& typed, const std::string& extension);

// Absolute and normalised, for saying exactly which file is written.
std::filesystem::path absolutePath(const std::filesystem::path& p);

// `p` as people read it: absolute, with the home folder ($HOME) shown as "~" ("~/creatures/a.beast.json").
// Paths outside the home folder are shown whole.
std::string displayPath(const std::filesystem::path& p);

// The first "examples" folder beside one of the animal library folders (assets/animals ->
// assets/examples), or empty.
std::filesystem::path examplesFolder(const std::vector<std::filesystem::path>& libraryDirs);

// The creature documents in an examples folder, for File > Open Example: each file with the name
// people read ("horse_on_cat_legs.beast.json" -> "Horse on cat legs"), sorted by that name.
struct ExampleFile {
  std::filesystem::path file;
  std::string name;
};
std::vector<ExampleFile> listExamples(const std::filesystem::path& folder);

}  // namespace bm::app
