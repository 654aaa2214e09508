#include "app/platform/user_dirs.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace bm::platform {
namespace fs = std::filesystem;
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The value of one KEY="..." line, or nullopt when the line is not of that form.
std::optional<fs::path> parseLine(const std::string& line, const std::string& key, const fs::path& home) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line.compare(i, key.size(), key) != 0) return std::nullopt;
  i = line.find_first_not_of(" \t", i + key.size());
  if (i == std::string::npos || line[i] != '=') return std::nullopt;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line[i] != '"') return std::nullopt;
  ++i;
  bool fromHome = line.compare(i, 5, "$HOME") == 0;
  if (fromHome) {
    i += 5;
    if (i < line.size() && line[i] == '/') ++i;
    else if (i >= line.size() || line[i] != '"') return std::nullopt;  // "$HOMEX" is no form
  } else if (i >= line.size() || line[i] != '/') {
    return std::nullopt;  // only $HOME-relative or absolute paths are allowed
  }
  std::string value;
  for (; i < line.size() && line[i] != '"'; ++i) {
    if (line[i] == '\\' && i + 1 < line.size()) ++i;
    value += line[i];
  }
  if (i >= line.size()) return std::nullopt;  // no closing quote
  fs::path p = fromHome ? (value.empty() ? home : home / value) : fs::path(value);
  return p.lexically_normal();
}

fs::path withoutTrailingSlash(fs::path p) {
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace

std::optional<fs::path> parseUserDir(const std::string& fileText, const std::string& key, const fs::path& home) {
  std::optional<fs::path> found;
  std::stringstream lines(fileText);
  std::string line;
  while (std::getline(lines, line)) {
    std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (std::optional<fs::path> p = parseLine(line, key, home)) found = withoutTrailingSlash(*p);
  }
  return found;
}

fs::path documentsFolder() {
  const std::string home = env("HOME");
  if (home.empty()) {
    std::error_code ec;
    fs::path here = fs::current_path(ec);
    return ec ? fs::path(".") : here;
  }
  const std::string config = env("XDG_CONFIG_HOME");
  fs::path file = (config.empty() ? fs::path(home) / ".config" : fs::path(config)) / "user-dirs.dirs";
  std::ifstream in(file, std::ios::binary);
  if (in) {
    std::stringstream text;
    text << in.rdbuf();
    if (std::optional<fs::path> p = parseUserDir(text.str(), "XDG_DOCUMENTS_DIR", withoutTrailingSlash(home))) return *p;
  }
  return withoutTrailingSlash(home) / "Documents";
}

fs::path documentsFolderForWriting() {
  fs::path d = documentsFolder();
  std::error_code ec;
  if (fs::is_directory(d, ec)) return d;
  fs::create_directories(d, ec);
  if (!ec && fs::is_directory(d, ec)) return d;
  const std::string home = env("HOME");
  return home.empty() ? d.parent_path() : withoutTrailingSlash(home);
}

}  // namespace bm::platform
