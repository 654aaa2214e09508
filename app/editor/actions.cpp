// Actions shared by the menus, the keys and drag-and-drop: each wraps a model command with what
// the window adds (messages, recent files, the unsaved-work question).
#include <utility>

#include "app/editor/editor_app.h"
#include "app/editor/model/whole_animal.h"
#include "app/platform/user_dirs.h"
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
  app.settings.matchSizes = app.model.matchSizes;
  app.settings.keepPosture = app.model.keepPosture;
  app.settings.autoStand = app.model.autoStand;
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
                           openPathDialog(app, "saveas", suggestedPath(app, ".beast.json"));
                           return;
                         }
                         saveFile(app);
                         if (!isDirty(app.model, app.file)) then();
                       }});
  q.answers.push_back({"Discard changes", then});
  q.answers.push_back({"Cancel", [] {}});
  q.enterAnswer = q.escapeAnswer = 2;  // Enter keeps the file on disk as it is and the work open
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
        app.finalEvaluator.clear();
        app.shown.reset();
        buildSilhouette(app);
      }
    }
    CommandResult r = openDocument(app.model, app.file, file);
    reportResult(app, r);
    if (r.ok) {
      rememberRecent(app, file);
      app.view.autoFrame = app.view.frameRequested = true;
      clearAutosave(app.autosave);
    }
  });
}

void saveFile(EditorApp& app, const fs::path& file) {
  CommandResult r = saveDocument(app.model, app.file, file, app.baseLibraryDirs);
  reportResult(app, r);
  if (r.ok) {
    rememberRecent(app, app.file.path);
    clearAutosave(app.autosave);
  }
}

void newFile(EditorApp& app) {
  askIfUnsaved(app, "Start a new creature", [&app] {
    newDocument(app.model, app.file);
    app.view.autoFrame = app.view.frameRequested = true;
    app.say("new creature: pick an animal for each slot on the left, or start from a whole animal");
    clearAutosave(app.autosave);
  });
}

void newFromAnimal(EditorApp& app, const std::string& animal) {
  askIfUnsaved(app, "Start a new creature", [&app, animal] {
    newDocument(app.model, app.file);
    clearAutosave(app.autosave);
    CommandResult r = placeWholeAnimal(app.model, animal);
    if (r.ok) {
      r.message += ". Change any slot on the left; click a part to select its group (Ctrl+Z undoes)";
      app.view.autoFrame = app.view.frameRequested = true;
    }
    reportResult(app, r);
  });
}

std::string suggestedPath(const EditorApp& app, const char* ext) {
  fs::path p = app.file.path.empty() ? platform::documentsFolderForWriting() / "creature.beast.json"
                                     : absolutePath(app.file.path);
  std::string stem = p.filename().string();
  if (auto dot = stem.find('.'); dot != std::string::npos) stem = stem.substr(0, dot);
  return (p.parent_path() / (stem + ext)).string();
}

std::string openFolder(const EditorApp& app) {
  // The document's folder, else the last one worked in, else (a newcomer) the examples.
  fs::path dir = !app.file.path.empty()             ? absolutePath(app.file.path).parent_path()
                 : !app.settings.recentFiles.empty() ? absolutePath(app.settings.recentFiles.front()).parent_path()
                                                     : examplesFolder(app.baseLibraryDirs);
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec)) dir = examplesFolder(app.baseLibraryDirs);
  if (dir.empty()) dir = platform::documentsFolder();
  if (!fs::is_directory(dir, ec)) dir = dir.parent_path();  // no documents folder yet: the home folder
  return (dir / "").string();
}

void requestQuit(EditorApp& app) {
  askIfUnsaved(app, "Quit", [&app] { app.quitConfirmed = true; });
}

}  // namespace bm::app
