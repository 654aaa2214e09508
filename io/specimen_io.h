// specimen.json: the measurements a built-in animal is built from (issue 3; docs/formats.md,
// "specimen.json"). Reading checks every field and reports the file, the field and what was
// expected; writing is atomic and deterministic (fixed key order, fixed float formatting), so
// that reading and writing a specimen gives back the same bytes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/builder/specimen.h"
#include "io/atomic_file.h"
#include "io/problem.h"

namespace bm::io {

struct SpecimenReadResult {
  std::optional<builder::Specimen> specimen;  // empty when there were errors
  Problems problems;
};

// Parses specimen JSON text; `file` names the source in problems. Unknown fields are ignored.
SpecimenReadResult parseSpecimen(const std::string& text, const std::string& file);

// Reads and parses a specimen.json file.
SpecimenReadResult readSpecimen(const std::filesystem::path& file);

// The JSON text of a specimen (ends with a newline).
std::string specimenToJson(const builder::Specimen& s);

WriteResult writeSpecimen(const builder::Specimen& s, const std::filesystem::path& file);

}  // namespace bm::io
