#include "app/editor/model/document_files.h"

#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "app/editor/model/file_paths.h"
#include "engine/creature/placement.h"
#include "engine/creature/size_match.h"
#include "io/atomic_file.h"
#include "io/document_io.h"

namespace bm::app {
namespace fs = std::filesystem;

bool isDirty(const EditorModel& m, const DocumentFile& f) { return m.current != f.saved; }

void newDocument(EditorModel& m, DocumentFile& f) {
  reset(m, m.library, {});
  f = DocumentFile{};
}

OpenedDocument readDocument(const fs::path& file, const Library& lib) {
  OpenedDocument out;
  io::LoadedDocument loaded = io::loadDocument(file);
  if (io::hasErrors(loaded.problems)) {
    for (const io::Problem& p : loaded.problems)
      if (p.severity == io::Problem::Severity::Error) out.error += (out.error.empty() ? "" : "\n") + p.str();
    return out;
  }
  std::vector<DocumentProblem> problems = checkDocument(lib, loaded.document);
  if (!problems.empty()) {
    for (const DocumentProblem& p : problems)
      out.error += (out.error.empty() ? "" : "\n") + file.string() + ": " + p.field + ": " + p.message;
    return out;
  }
  // A format-1 document's unlinked connections without a hold are held where they are now.
  holdUnlinked(lib, loaded.document);
  // Parts the file gives no scale (written by hand) are sized to their sockets, as on arrival.
  fitUnscaledParts(lib, loaded.document, loaded.withoutScale);
  out.snapshot = EditorSnapshot{loaded.document};
  out.libraryDirs = loaded.libraryDirs;
  return out;
}

CommandResult openDocument(EditorModel& m, DocumentFile& f, const fs::path& file) {
  if (!m.library) return {false, "no animal library is loaded"};
  OpenedDocument d = readDocument(file, *m.library);
  if (!d.snapshot) return {false, "could not open " + displayPath(file) + ":\n" + d.error};
  reset(m, m.library, *d.snapshot);
  f.path = file;
  f.saved = *d.snapshot;
  f.libraryDirs = d.libraryDirs;
  return {true, "opened " + displayPath(file)};
}

CommandResult saveDocument(EditorModel& m, DocumentFile& f, const fs::path& file,
                           const std::vector<fs::path>& libraryFolders) {
  fs::path target = file.empty() ? f.path : file;
  if (target.empty()) return {false, "Save: choose a file name (Save As)"};
  io::OutputSet out;
  for (const std::vector<fs::path>* dirs : {&std::as_const(f.libraryDirs), &libraryFolders})
    for (const fs::path& d : *dirs) out.protect(d, "in the animal library folder");
  out.add(target, io::encodeDocument(target, m.current.doc, f.libraryDirs));
  io::WriteResult w = out.commit();
  if (!w) return {false, "could not save: " + w.error};
  f.path = target;
  f.saved = m.current;
  return {true, "saved " + displayPath(target)};
}

std::string autosaveIfDue(const EditorModel& m, const DocumentFile& f, Autosave& a, double now, bool force) {
  if (a.dir.empty()) return {};
  if (!isDirty(m, f) || m.revision == a.savedRevision) return {};
  if (!force && now - a.lastSeconds < Autosave::kIntervalSeconds) return {};
  a.lastSeconds = now;
  std::error_code ec;
  fs::create_directories(a.dir, ec);
  if (ec) return "autosave: cannot create " + a.dir.string() + ": " + ec.message();
  io::OutputSet out;
  out.add(a.file(), io::encodeDocument(a.file(), m.current.doc, f.libraryDirs));
  out.add(a.sourceFile(), f.path.string());
  if (io::WriteResult w = out.commit(); !w) return "autosave: " + w.error;
  a.savedRevision = m.revision;
  return {};
}

void clearAutosave(const Autosave& a) {
  if (a.dir.empty()) return;
  std::error_code ec;
  fs::remove(a.file(), ec);
  fs::remove(a.sourceFile(), ec);
}

std::optional<Recovery> pendingRecovery(const Autosave& a) {
  std::error_code ec;
  if (a.dir.empty()) return std::nullopt;
  // An autosave killed between its two renames left a journal: finish it first, so that the
  // document and its source are of the same autosave (io/atomic_file.h).
  if (fs::is_directory(a.dir, ec)) io::cleanStaleTemporaries(a.dir);
  if (!fs::exists(a.file(), ec)) return std::nullopt;
  Recovery r;
  r.autosaveFile = a.file();
  std::ifstream in(a.sourceFile());
  std::stringstream ss;
  ss << in.rdbuf();
  r.source = ss.str();
  return r;
}

CommandResult recover(EditorModel& m, DocumentFile& f, const Recovery& r) {
  if (!m.library) return {false, "no animal library is loaded"};
  OpenedDocument d = readDocument(r.autosaveFile, *m.library);
  if (!d.snapshot) return {false, "could not recover: " + d.error};
  reset(m, m.library, *d.snapshot);
  f = DocumentFile{};
  f.path = r.source;
  f.libraryDirs = d.libraryDirs;
  // The saved version is whatever the source holds now (nothing for a new document): the
  // recovered work counts as unsaved until saved.
  if (!r.source.empty())
    if (OpenedDocument s = readDocument(r.source, *m.library); s.snapshot) f.saved = *s.snapshot;
  return {true, "recovered unsaved work" + (r.source.empty() ? std::string() : " on " + displayPath(r.source))};
}

}  // namespace bm::app
