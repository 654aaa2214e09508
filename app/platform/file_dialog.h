// The desktop's own file dialog, behind one small interface: the XDG desktop portal's
// FileChooser over D-Bus (portal_dialog.cpp), else zenity or kdialog when installed
// (command_dialog.cpp). A dialog runs outside the editor (another process), so the editor asks
// for its outcome once a frame and never waits: poll() does not block.
//
// App-layer code with no engine, io, render or window dependency; the editor's glue is
// app/editor/file_dialogs.cpp, and its typed-path dialog stays the fallback when none starts.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace bm::platform {

struct FileFilter {
  std::string name;                   // "Creature documents"
  std::vector<std::string> patterns;  // globs: "*.beast.json"
};

struct FileDialogRequest {
  bool save = false;                 // a Save dialog (asks before replacing), else Open
  std::string title;                 // the dialog's window title
  std::string acceptLabel;           // its OK button ("Export"); empty: the dialog's own
  std::filesystem::path folder;      // where it starts (absolute)
  std::string name;                  // Save: the suggested file name
  std::vector<FileFilter> filters;   // the first one is selected
  unsigned long parentWindow = 0;    // the X11 window it belongs to (0: none)
};

enum class DialogState { Pending, Chosen, Cancelled, Failed };

struct DialogOutcome {
  DialogState state = DialogState::Pending;
  std::filesystem::path path;  // Chosen: absolute
  std::string error;           // Failed: why, for the status line
};

// One open dialog. Destroying it closes the dialog when it is still open.
class FileDialog {
 public:
  virtual ~FileDialog() = default;
  // Never blocks. Once it returns anything but Pending it keeps returning that.
  virtual DialogOutcome poll() = 0;
  virtual std::string backend() const = 0;  // "the desktop portal", "zenity", "kdialog"
};

// One way to show a dialog.
class FileDialogBackend {
 public:
  virtual ~FileDialogBackend() = default;
  virtual std::string name() const = 0;
  // Null, with `why` set, when it cannot start here (no session bus, not installed).
  virtual std::unique_ptr<FileDialog> start(const FileDialogRequest& request, std::string& why) const = 0;
};

// Tries the backends in turn: one that cannot start, or whose dialog fails (the portal has no
// file chooser, zenity cannot open the display), hands over to the next. A cancel ends the
// chain. Failed, naming every backend's reason, when none showed a dialog.
std::unique_ptr<FileDialog> startFirstAvailable(std::vector<std::unique_ptr<FileDialogBackend>> backends,
                                                FileDialogRequest request);

// What decides the backends and their order, read from the process's environment.
struct DesktopEnvironment {
  std::string path;            // $PATH, where zenity and kdialog are looked for
  std::string currentDesktop;  // $XDG_CURRENT_DESKTOP ("GNOME", "KDE", "ubuntu:GNOME")
};
DesktopEnvironment desktopEnvironment();

// The portal first, then kdialog before zenity on KDE and zenity before kdialog elsewhere.
std::vector<std::unique_ptr<FileDialogBackend>> desktopBackends(const DesktopEnvironment& env);

// The portal and the two programs, one each (desktopBackends puts them in order).
std::unique_ptr<FileDialogBackend> portalBackend();
std::unique_ptr<FileDialogBackend> zenityBackend(const std::string& searchPath);
std::unique_ptr<FileDialogBackend> kdialogBackend(const std::string& searchPath);

}  // namespace bm::platform
