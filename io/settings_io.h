// The editor's settings file: $XDG_CONFIG_HOME/beastmaster/settings.json (else
// ~/.config/beastmaster/settings.json). Small, forgiving: an unreadable or partly wrong file
// gives the defaults for what is wrong plus a problem naming the field; it never stops the editor.
//
// { "format": "beastmaster-settings", "version": 1, "navigation": "maya" | "blender",
//   "recentFiles": ["/abs/a.beast.json", ...], "window": [width, height],
//   "snapToSocket": true, "matchSizes": true, "keepPosture": true, "autoStand": true,
//   "mirror": false, "nativeDialogs": true }
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/problem.h"

namespace bm::io {

struct EditorSettings {
  std::string navigation = "maya";  // "maya" or "blender"
  std::vector<std::string> recentFiles;  // most recent first, at most kMaxRecentFiles
  int windowWidth = 1400;
  int windowHeight = 860;
  bool snapToSocket = true;
  bool matchSizes = true;
  bool keepPosture = true;
  bool autoStand = true;
  bool mirror = false;
  bool nativeDialogs = true;  // the desktop's file dialogs (portal, zenity, kdialog) when there is one
  bool operator==(const EditorSettings& o) const {
    return navigation == o.navigation && recentFiles == o.recentFiles &&
           windowWidth == o.windowWidth && windowHeight == o.windowHeight &&
           snapToSocket == o.snapToSocket && matchSizes == o.matchSizes &&
           keepPosture == o.keepPosture && autoStand == o.autoStand && mirror == o.mirror &&
           nativeDialogs == o.nativeDialogs;
  }
};
inline constexpr std::size_t kMaxRecentFiles = 10;

// $XDG_CONFIG_HOME/beastmaster (or $HOME/.config/beastmaster); empty when neither is set.
std::filesystem::path configDir();
// $XDG_STATE_HOME/beastmaster (or $HOME/.local/state/beastmaster); empty when neither is set.
std::filesystem::path stateDir();

struct LoadedSettings {
  EditorSettings settings;  // defaults for anything missing or wrong
  Problems problems;        // a missing file is not a problem
};
LoadedSettings loadSettings(const std::filesystem::path& file);
// Creates the folder when missing; writes atomically.
WriteResult saveSettings(const std::filesystem::path& file, const EditorSettings& s);

// Puts `file` first in the list, dropping an older entry for it and anything past the limit.
void addRecentFile(EditorSettings& s, const std::string& file);

}  // namespace bm::io
