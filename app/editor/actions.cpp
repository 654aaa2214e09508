// Actions shared by the menus, the keys and drag-and-drop: each wraps a model command with what
// the window adds (messages, recent files, the unsaved-work question).
#include <utility>

#include "app/editor/editor_app.h"
#include "io/document_io.h"

namespace bm::app {
namespace fs = std::filesystem;

void reportResult(EditorApp& app, const CommandResult& r) {
  if (!r.message.empty() || !r.ok) app.say(r.message.empty() ? "nothing changed" : r.message, !r.ok);
}

void saveSettingsNow(EditorApp& app) {
  if (app.settingsFile.empty()) return;
  app.settings.navigation = app.view.navigation == NavigationStyle::Blender ? "blender" : "maya";
  app.settings.mirror = app.model.mirror;
  app.settings.snapToSocket = app.model.snapToSocket;
  if (io::WriteResult w = io::saveSettings(app.settingsFile, app.settings); !w) app.say("settings: " + w.error, true);
}

void rememberRecent(EditorApp& app, const fs::path& file) {
  std::error_code ec;
  fs::path abs = fs::absolute(file, ec);
  io::addRecentFile(app.settings, (ec ? file : abs).lexically_normal().string());
  saveSettingsNow(app);
}

void askIfUnsaved(EditorApp& app, const std::string& what, std::function<void()> then) {
  if (!isDirty(app.model, app.file)) {
    then();
    return;
  }
  PendingQuestion q;
  q.title = "Unsaved changes";
  q.text = "The creature has changes that are not saved. " + what + " anyway?";
  q.answers.push_back({"Save first", [&app, then] {
                         if (app.file.path.empty()) {
                           app.say("Save As first: the creature has no file name yet", true);
                           app.pathDialog = "saveas";
                           return;
                         }
                         saveFile(app);
                         if (!isDirty(app.model, app.file)) then();
                       }});
  q.answers.push_back({"Discard changes", then});
  q.answers.push_back({"Cancel", [] {}});
  app.question = std::move(q);
}

void openFile(EditorApp& app, const fs::path& file) {
  askIfUnsaved(app, "Open " + file.filename().string(), [&app, file] {
    // A document may name extra animal folders: load them first, keep the old library on failure.
    io::LoadedDocument peek = io::loadDocument(file);
    if (!io::hasErrors(peek.problems) && !peek.libraryDirs.empty()) {
      std::vector<fs::path> dirs = app.baseLibraryDirs;
      for (const fs::path& d : peek.libraryDirs) dirs.push_back(d);
      io::LoadedLibrary lib = io::loadLibrary(dirs);
      if (readDocument(file, lib.library).snapshot) {
        app.lib = std::move(lib);
        app.model.library = &app.lib.library;
        app.evaluator.clear();
        app.shown.reset();
        buildSilhouette(app);
      }
    }
    CommandResult r = openDocument(app.model, app.file, file);
    reportResult(app, r);
    if (r.ok) {
      rememberRecent(app, file);
      app.view.frameRequested = true;
      clearAutosave(app.autosave);
    }
  });
}

void saveFile(EditorApp& app, const fs::path& file) {
  CommandResult r = saveDocument(app.model, app.file, file);
  reportResult(app, r);
  if (r.ok) {
    rememberRecent(app, app.file.path);
    clearAutosave(app.autosave);
  }
}

void newFile(EditorApp& app) {
  askIfUnsaved(app, "Start a new creature", [&app] {
    newDocument(app.model, app.file);
    app.say("new creature");
    clearAutosave(app.autosave);
  });
}

void requestQuit(EditorApp& app) {
  askIfUnsaved(app, "Quit", [&app] { app.quitConfirmed = true; });
}

}  // namespace bm::app
