// The user's documents folder, as the desktop defines it (XDG user directories): the
// XDG_DOCUMENTS_DIR line of $XDG_CONFIG_HOME/user-dirs.dirs (else ~/.config/user-dirs.dirs),
// which `xdg-user-dirs-update` writes in the user's language ("~/Dokumente"), else
// ~/Documents. New documents, Save As, exports and screenshots start there.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace bm::platform {

// The value of `key` ("XDG_DOCUMENTS_DIR") in the text of a user-dirs.dirs file: lines of the
// form KEY="$HOME/sub/dir" or KEY="/absolute/dir", backslash escapes taken literally, comments
// and other forms ignored, the last line for the key winning (as the shell that xdg-user-dir
// sources it with would). nullopt when the key has no valid line.
std::optional<std::filesystem::path> parseUserDir(const std::string& fileText, const std::string& key,
                                                  const std::filesystem::path& home);

// The documents folder for $HOME and $XDG_CONFIG_HOME (read now): the configured one, else
// $HOME/Documents; the current folder only when $HOME is not set. It may not exist yet.
std::filesystem::path documentsFolder();

// documentsFolder(), created when missing (a save dialog is about to open there, or a
// screenshot is written); $HOME when it cannot be created.
std::filesystem::path documentsFolderForWriting();

}  // namespace bm::platform
