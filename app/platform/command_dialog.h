// File dialogs shown by a helper program, zenity (GTK) or kdialog (KDE): the command line for a
// request, and what the program printed read back. The program runs as a child process
// (child_process.h); it prints the chosen path and exits 0, or exits 1 when cancelled.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/platform/file_dialog.h"

namespace bm::platform {

// The first executable `program` in the colon-separated `searchPath`, or empty.
std::filesystem::path findProgram(const std::string& program, const std::string& searchPath);

// argv for zenity 3.x: --file-selection [--save --confirm-overwrite] --title --filename
// (folder/ or folder/name) --file-filter "Name | *.a *.b" per filter, --modal --attach WINDOW.
std::vector<std::string> zenityArguments(const std::filesystem::path& program, const FileDialogRequest& r);

// argv for kdialog: --title, --getopenfilename FOLDER/ or --getsavefilename FOLDER/NAME, then
// the filters in Qt's form, one a line ("Name (*.a *.b)": kdialog 22.12 shows KDE's older
// "*.a|Name" form by its pattern only), --attach WINDOW.
std::vector<std::string> kdialogArguments(const std::filesystem::path& program, const FileDialogRequest& r);

// The path a dialog program printed (its first line, without the newline), or nullopt with
// `error` when it printed none or a relative one.
std::optional<std::filesystem::path> parseChosenPath(const std::string& printed, std::string& error);

// What an exit means: 0 chosen (the path parsed from stdout), 1 cancelled, anything else (or a
// signal, exitCode < 0) failed, naming the program and its last line on stderr.
DialogOutcome commandOutcome(const std::string& program, int exitCode, const std::string& out, const std::string& err);

}  // namespace bm::platform
