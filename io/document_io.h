// Creature documents on disk (docs/formats.md, "Creature document").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/document.h"
#include "io/atomic_file.h"
#include "io/problem.h"

namespace bm::io {

// A creature document is a few kilobytes; past this it is not one (and would take long to read).
inline constexpr std::uintmax_t kMaxDocumentBytes = 1u << 20;
inline constexpr std::size_t kMaxLibraryEntries = 64;  // "library" folders; more is not a hand-written list

struct LoadedDocument {
  Document document;
  std::vector<std::filesystem::path> libraryDirs;  // "library" entries, resolved against the file
  Problems problems;  // any error: `document` is empty and must not be used
  // Parts that name no `scale` (a hand-written document): the editor and the command line size
  // them to their sockets on load (engine/creature/size_match.h fitUnscaledParts).
  std::vector<Slot> withoutScale;
};

// Reads `file`, holding it to the limits of docs/formats.md ("Creature document"): at most
// kMaxDocumentBytes, kMaxDocumentParts parts, kMaxDocumentConnections connections, translate,
// rotate and scale within engine/document.h's limits. Does not look at the library folders.
LoadedDocument loadDocument(const std::filesystem::path& file);
// The bytes saveDocument writes.
std::string encodeDocument(const std::filesystem::path& file, const Document& doc,
                           const std::vector<std::filesystem::path>& libraryDirs = {});
WriteResult saveDocument(const std::filesystem::path& file, const Document& doc,
                         const std::vector<std::filesystem::path>& libraryDirs = {});

}  // namespace bm::io
