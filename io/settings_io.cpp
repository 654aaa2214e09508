#include "io/settings_io.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace bm::io {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {
fs::path xdgDir(const char* var, const char* homeFallback) {
  if (const char* v = std::getenv(var); v && *v) return fs::path(v) / "beastmaster";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / homeFallback / "beastmaster";
  return {};
}
}  // namespace

fs::path configDir() { return xdgDir("XDG_CONFIG_HOME", ".config"); }
fs::path stateDir() { return xdgDir("XDG_STATE_HOME", ".local/state"); }

LoadedSettings loadSettings(const fs::path& file) {
  LoadedSettings out;
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  auto problem = [&](const std::string& field, const std::string& message) {
    out.problems.push_back({Problem::Severity::Warning, file.string(), field, message});
  };
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  Json j = Json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    problem("", "not a JSON object; using default settings");
    return out;
  }
  EditorSettings& s = out.settings;
  if (auto it = j.find("navigation"); it != j.end()) {
    if (it->is_string() && (*it == "maya" || *it == "blender")) s.navigation = it->get<std::string>();
    else problem("navigation", "expected \"maya\" or \"blender\", found " + it->dump());
  }
  if (auto it = j.find("recentFiles"); it != j.end()) {
    if (!it->is_array()) {
      problem("recentFiles", "expected an array of paths");
    } else {
      for (std::size_t i = 0; i < it->size(); ++i) {
        const Json& f = (*it)[i];
        if (f.is_string() && s.recentFiles.size() < kMaxRecentFiles) s.recentFiles.push_back(f.get<std::string>());
        else if (!f.is_string()) problem("recentFiles[" + std::to_string(i) + "]", "expected a path string");
      }
    }
  }
  if (auto it = j.find("window"); it != j.end()) {
    bool ok = it->is_array() && it->size() == 2 && (*it)[0].is_number_integer() && (*it)[1].is_number_integer();
    int w = ok ? (*it)[0].get<int>() : 0, h = ok ? (*it)[1].get<int>() : 0;
    if (ok && w >= 320 && h >= 240 && w <= 16384 && h <= 16384) {
      s.windowWidth = w;
      s.windowHeight = h;
    } else {
      problem("window", "expected [width, height] in pixels, 320x240 to 16384x16384, found " + it->dump());
    }
  }
  const std::pair<const char*, bool*> flags[] = {
      {"snapToSocket", &s.snapToSocket}, {"matchSizes", &s.matchSizes}, {"keepPosture", &s.keepPosture},
      {"autoStand", &s.autoStand},       {"mirror", &s.mirror},         {"nativeDialogs", &s.nativeDialogs}};
  for (auto [key, field] : flags) {
    if (auto it = j.find(key); it != j.end()) {
      if (it->is_boolean()) *field = it->get<bool>();
      else problem(key, "expected true or false, found " + it->dump());
    }
  }
  return out;
}

WriteResult saveSettings(const fs::path& file, const EditorSettings& s) {
  Json j = Json::object();
  j["format"] = "beastmaster-settings";
  j["version"] = 1;
  j["navigation"] = s.navigation;
  j["recentFiles"] = s.recentFiles;
  j["window"] = Json::array({s.windowWidth, s.windowHeight});
  j["snapToSocket"] = s.snapToSocket;
  j["matchSizes"] = s.matchSizes;
  j["keepPosture"] = s.keepPosture;
  j["autoStand"] = s.autoStand;
  j["mirror"] = s.mirror;
  j["nativeDialogs"] = s.nativeDialogs;
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  if (ec) return {false, file.parent_path().string() + ": cannot create the folder: " + ec.message()};
  return writeFileAtomic(file, j.dump(2) + "\n");
}

void addRecentFile(EditorSettings& s, const std::string& file) {
  auto& r = s.recentFiles;
  for (auto it = r.begin(); it != r.end();)
    it = *it == file ? r.erase(it) : it + 1;
  r.insert(r.begin(), file);
  if (r.size() > kMaxRecentFiles) r.resize(kMaxRecentFiles);
}

}  // namespace bm::io
