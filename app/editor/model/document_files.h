// Files: new, open, save, save as, autosave and crash recovery, over io/document_io.h. A failed
// open or save leaves the model exactly as it was and says why.
//
// Autosave writes the current document to <stateDir>/autosave.beast.json and the path it belongs
// to (empty for an unsaved new document) to <stateDir>/autosave.source, at most every few
// seconds while there are unsaved changes. A clean exit or a save removes both; finding them at
// start-up means the last session did not end cleanly, and the editor offers to recover.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/editor/model/editor_model.h"

namespace bm::app {

struct DocumentFile {
  std::filesystem::path path;  // empty: never saved
  EditorSnapshot saved;        // what is on disk (dirty = differs from the model)
  std::vector<std::filesystem::path> libraryDirs;  // the document's extra animal folders
};

bool isDirty(const EditorModel& m, const DocumentFile& f);

void newDocument(EditorModel& m, DocumentFile& f);

struct OpenedDocument {
  std::optional<EditorSnapshot> snapshot;  // empty on failure
  std::vector<std::filesystem::path> libraryDirs;
  std::string error;  // every problem, one per line, naming file and field
};
// Reads and checks a document against `lib`; does not touch any model.
OpenedDocument readDocument(const std::filesystem::path& file, const Library& lib);
// readDocument, then on success replaces the model (history cleared) and the file record.
CommandResult openDocument(EditorModel& m, DocumentFile& f, const std::filesystem::path& file);

// Saves to `file` (Save As) or to f.path when `file` is empty (Save); on success f.path and
// f.saved follow. Written as io/atomic_file.h writes (mode kept, stale temporaries cleaned); a
// target in one of `libraryFolders` or the document's own library folders is refused.
CommandResult saveDocument(EditorModel& m, DocumentFile& f, const std::filesystem::path& file = {},
                           const std::vector<std::filesystem::path>& libraryFolders = {});

struct Autosave {
  std::filesystem::path dir;      // empty: autosave off (no XDG state or home folder)
  std::uint64_t savedRevision = 0;
  double lastSeconds = -1e9;
  static constexpr double kIntervalSeconds = 5;
  std::filesystem::path file() const { return dir / "autosave.beast.json"; }
  std::filesystem::path sourceFile() const { return dir / "autosave.source"; }
};
// Writes the autosave when the model has unsaved changes newer than the last autosave and the
// interval has passed (`nowSeconds` any monotonic clock); returns an error message or empty.
// The document and its source file are written together, all or nothing.
std::string autosaveIfDue(const EditorModel& m, const DocumentFile& f, Autosave& a, double nowSeconds,
                          bool force = false);
// Removes the autosave files (clean exit, save, discarded recovery).
void clearAutosave(const Autosave& a);

struct Recovery {
  std::filesystem::path autosaveFile;
  std::filesystem::path source;  // the document it was an unsaved version of; may be empty
};
// The recovery on offer at start-up, if the last session left an autosave behind. An autosave
// that was killed while it wrote is first finished or dropped (io::cleanStaleTemporaries), so
// the document and the source offered are always of the same autosave.
std::optional<Recovery> pendingRecovery(const Autosave& a);
// Loads the autosave into the model as unsaved changes to `source` (so Save writes there).
CommandResult recover(EditorModel& m, DocumentFile& f, const Recovery& r);

}  // namespace bm::app
