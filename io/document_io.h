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
  // Connections marked "unlinked": their effect stays, but the editor selects and moves the two
  // parts separately (thesis 4.6, the first disconnect mode). A subset of document.connections.
  std::vector<PartConnection> unlinked;
  Problems problems;  // any error: `document` is empty and must not be used
};

LoadedDocument loadDocument(const std::filesystem::path& file);
// `unlinked`: connections of `doc` to mark "unlinked": true.
WriteResult saveDocument(const std::filesystem::path& file, const Document& doc,
                         const std::vector<std::filesystem::path>& libraryDirs = {},
                         const std::vector<PartConnection>& unlinked = {});

}  // namespace bm::io
