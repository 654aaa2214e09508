#include "app/editor/model/file_paths.h"

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace bm::app {
namespace fs = std::filesystem;
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// `extensions` may list several, separated by '|' (".glb|.gltf").
bool endsWithOneOf(const std::string& s, const std::string& extensions) {
  for (std::size_t from = 0;;) {
    const std::size_t bar = extensions.find('|', from);
    if (endsWith(s, extensions.substr(from, bar == std::string::npos ? std::string::npos : bar - from))) return true;
    if (bar == std::string::npos) return false;
    from = bar + 1;
  }
}

}  // namespace

fs::path absolutePath(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

FolderListing listFolder(const fs::path& typed, const std::string& extension) {
  FolderListing out;
  std::error_code ec;
  fs::path folder = typed;
  if (!typed.empty() && !fs::is_directory(typed, ec)) folder = typed.parent_path();
  if (folder.empty()) folder = ".";
  out.folder = absolutePath(folder);
  fs::directory_iterator it(out.folder, ec), end;
  if (ec) {
    out.error = "cannot read " + out.folder.string() + ": " + ec.message();
    return out;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) out.folders.push_back(name);
    else if (endsWithOneOf(name, extension)) out.files.push_back(name);
  }
  std::sort(out.folders.begin(), out.folders.end());
  std::sort(out.files.begin(), out.files.end());
  return out;
}

fs::path withExtension(const fs::path& typed, const std::string& extension) {
  std::error_code ec;
  if (typed.empty() || typed.filename().empty() || fs::is_directory(typed, ec)) return typed;
  std::string name = typed.filename().string();
  if (endsWith(name, extension)) return typed;
  if (extension == ".beast.json" && endsWith(name, ".json")) return typed;
  fs::path out = typed;
  out.replace_filename(name + extension);
  return out;
}

fs::path examplesFolder(const std::vector<fs::path>& libraryDirs) {
  for (const fs::path& d : libraryDirs) {
    std::error_code ec;
    fs::path a = absolutePath(d);
    if (a.filename().empty()) a = a.parent_path();  // "assets/animals/"
    fs::path e = a.parent_path() / "examples";
    if (fs::is_directory(e, ec)) return e;
  }
  return {};
}

std::vector<ExampleFile> listExamples(const fs::path& folder) {
  std::vector<ExampleFile> out;
  if (folder.empty()) return out;
  for (const fs::path& f : listFolder(folder / "", ".beast.json").files) {
    std::string name = f.string().substr(0, f.string().find('.'));
    std::replace(name.begin(), name.end(), '_', ' ');
    if (name.empty()) continue;
    if (name[0] >= 'a' && name[0] <= 'z') name[0] = char(name[0] - 'a' + 'A');
    out.push_back({absolutePath(folder / f), name});
  }
  std::sort(out.begin(), out.end(), [](const ExampleFile& a, const ExampleFile& b) { return a.name < b.name; });
  return out;
}

}  // namespace bm::app

namespace bm::app {

std::string displayPath(const std::filesystem::path& p) {
  const std::string abs = absolutePath(p).string();
  const char* home = std::getenv("HOME");
  if (!home || !*home) return abs;
  std::string h = absolutePath(home).string();
  while (h.size() > 1 && h.back() == '/') h.pop_back();
  if (h == "/" || abs.compare(0, h.size(), h) != 0) return abs;
  if (abs.size() == h.size()) return "~";
  return abs[h.size()] == '/' ? "~" + abs.substr(h.size()) : abs;
}

}  // namespace bm::app
