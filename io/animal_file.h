// animal.json (docs/formats.md "animal.json"). Internal to bm_io; library.h is the public way in.
#pragma once

#include <filesystem>
#include <string>

#include "engine/part.h"
#include "io/problem.h"

namespace bm::io {

// Whether `id` is a valid animal id: [a-z0-9_-]+.
bool isValidAnimalId(const std::string& id);

// Reads `file` into `out` (the id is the caller's: the folder name). Returns false with
// problems naming the file and field when it cannot be used.
bool readAnimalFile(const std::filesystem::path& file, AnimalInfo& out, Problems& problems);

// The animal.json text for `info`; `measurementsJson` (may be empty) must be a JSON object and
// is embedded as "measurements". Returns false with `error` set when it is not.
bool encodeAnimalFile(const AnimalInfo& info, const std::string& measurementsJson, std::string& text,
                      std::string& error);

}  // namespace bm::io
