// Creature documents on disk (docs/formats.md, "Creature document").
#pragma once

#include <filesystem>
#include <vector>

#include "engine/document.h"
#include "io/atomic_file.h"
#include "io/problem.h"

namespace bm::io {

struct LoadedDocument {
  Document document;
  std::vector<std::filesystem::path> libraryDirs;  // "library" entries, resolved against the file
  Problems problems;  // any error: `document` is empty and must not be used
};

LoadedDocument loadDocument(const std::filesystem::path& file);
WriteResult saveDocument(const std::filesystem::path& file, const Document& doc,
                         const std::vector<std::filesystem::path>& libraryDirs = {});

}  // namespace bm::io
