#include <cstdlib>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "app/cli/commands.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {
fs::path executableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}
}  // namespace

std::vector<fs::path> defaultLibraryDirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("BEASTMASTER_LIBRARY"); env && *env) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) dirs.emplace_back(item);
    return dirs;
  }
  std::error_code ec;
  fs::path exeDir = executableDir();
  // Installed or built: <prefix>/share/beastmaster/animals, build/../assets/animals, source tree.
  for (const fs::path& candidate :
       {exeDir / "../share/beastmaster/animals", exeDir / "assets/animals",
        exeDir / "../assets/animals", fs::path(BM_SOURCE_DIR) / "assets/animals"}) {
    if (!exeDir.empty() && fs::is_directory(candidate, ec)) {
      dirs.push_back(fs::weakly_canonical(candidate, ec));
      break;
    }
  }
  const fs::path user = userLibraryDir();
  if (!user.empty() && fs::is_directory(user, ec)) dirs.push_back(user);
  return dirs;
}

fs::path userLibraryDir() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return fs::path(xdg) / "beastmaster/animals";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".local/share/beastmaster/animals";
  return {};
}

}  // namespace bm::app
