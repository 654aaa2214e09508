// Editor settings: round trip, defaults for what is wrong, recent-file order.
#include "io/settings_io.h"
#include "tests/io/io_test_util.h"

using namespace bm;
using namespace bm::iotest;

TEST_CASE("settings save and load back equal", "[io][settings]") {
  TempDir tmp;
  io::EditorSettings s;
  s.navigation = "blender";
  s.recentFiles = {"/a/b.beast.json", "/c.beast.json"};
  s.windowWidth = 1000;
  s.windowHeight = 700;
  s.mirror = true;
  s.snapToSocket = false;
  s.nativeDialogs = false;
  fs::path file = tmp.path / "sub" / "settings.json";
  REQUIRE(io::saveSettings(file, s).ok);
  io::LoadedSettings back = io::loadSettings(file);
  CHECK(back.problems.empty());
  CHECK(back.settings == s);
}

TEST_CASE("a missing settings file gives the defaults without a problem", "[io][settings]") {
  TempDir tmp;
  io::LoadedSettings s = io::loadSettings(tmp.path / "none.json");
  CHECK(s.problems.empty());
  CHECK(s.settings == io::EditorSettings{});
}

TEST_CASE("wrong settings fields fall back to defaults and are named", "[io][settings]") {
  TempDir tmp;
  fs::path file = tmp.path / "settings.json";
  std::ofstream(file) << R"({"navigation": "houdini", "window": [10, 10], "mirror": "yes", "recentFiles": ["/x", 3], "nativeDialogs": 0})";
  io::LoadedSettings s = io::loadSettings(file);
  CHECK(s.settings.navigation == "maya");
  CHECK(s.settings.windowWidth == io::EditorSettings{}.windowWidth);
  CHECK(s.settings.mirror == false);
  CHECK(s.settings.recentFiles == std::vector<std::string>{"/x"});
  CHECK(s.settings.nativeDialogs == true);
  REQUIRE(s.problems.size() == 5);
  CHECK(s.problems[0].field == "navigation");
  std::ofstream(file) << "not json";
  CHECK(io::loadSettings(file).problems.size() == 1);
}

TEST_CASE("recent files: newest first, no repeats, at most ten", "[io][settings]") {
  io::EditorSettings s;
  for (int i = 0; i < 12; ++i) io::addRecentFile(s, "/f" + std::to_string(i));
  io::addRecentFile(s, "/f5");
  REQUIRE(s.recentFiles.size() == io::kMaxRecentFiles);
  CHECK(s.recentFiles[0] == "/f5");
  CHECK(s.recentFiles[1] == "/f11");
  CHECK(std::count(s.recentFiles.begin(), s.recentFiles.end(), "/f5") == 1);
}
