// Animal library discovery, loading, validation and writing (docs/formats.md).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/part.h"
#include "io/atomic_file.h"
#include "io/problem.h"

namespace bm::io {

struct LoadedAnimal {
  Animal animal;                  // parts that failed to load are left out
  std::filesystem::path dir;
  Problems problems;
};

// Loads one animal folder (animal.json + <Slot>.glb + <Slot>.json), validating everything.
LoadedAnimal loadAnimal(const std::filesystem::path& dir);

struct LoadedLibrary {
  Library library;  // every animal that loaded with at least one valid part, sorted by id
  std::map<std::string, std::filesystem::path> dirs;  // animal id -> folder
  Problems problems;
};

// Finds every folder with an animal.json directly under each of `dirs` (or `dirs` itself when it
// is an animal folder) and loads it.
LoadedLibrary loadLibrary(const std::vector<std::filesystem::path>& dirs);

// Writes animal.json, and <Slot>.glb + <Slot>.json for each part, atomically, into `dir`
// (created if missing). `measurementsJson` (may be empty) must be a JSON object; it is embedded
// as animal.json's "measurements". The animal is validated first (engine/validate.h) and nothing
// is written when it has any problem: what this writes, loadAnimal reads back identical.
// Part files of slots the animal does not have are removed from `dir`. Deterministic bytes.
WriteResult writeAnimal(const Animal& animal, const std::filesystem::path& dir,
                        const std::string& measurementsJson = {});

}  // namespace bm::io
