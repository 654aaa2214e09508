// Helpers for the file dialog tests: an environment variable set for one test, fake dialog
// programs (zenity, kdialog) that record how they were called and answer as told, and a poll
// loop with a deadline.
#pragma once

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "app/platform/file_dialog.h"
#include "tests/common/temp_dir.h"

namespace bm::dialogtest {
namespace fs = std::filesystem;
using testutil::TempDir;

// Sets (or with nullopt unsets) one environment variable until the end of the scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value->c_str(), 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A folder of fake dialog programs. Each records its argv (NUL-separated) in NAME.args and its
// pid in NAME.pid, then does what NAME.mode says: "choose:/path" prints the path and exits 0,
// "slow:/path" the same after half a second, "cancel" exits 1, "fail" says it cannot open the
// display and exits 255, "hang" sleeps for half a minute.
struct FakePrograms {
  TempDir dir{"bm_fake_dialogs"};
  ScopedEnv env{"FAKE_DIALOG_DIR", dir.path.string()};
  void install(const std::string& name, const std::string& mode) {
    fs::path exe = dir.path / name;
    writeText(exe,
              "#!/bin/sh\n"
              "name=$(basename \"$0\")\n"
              "printf '%s\\0' \"$0\" \"$@\" > \"$FAKE_DIALOG_DIR/$name.args\"\n"
              "echo $$ > \"$FAKE_DIALOG_DIR/$name.pid\"\n"
              "mode=$(cat \"$FAKE_DIALOG_DIR/$name.mode\")\n"
              "case \"$mode\" in\n"
              "  choose:*) printf '%s\\n' \"${mode#choose:}\"; exit 0;;\n"
              "  slow:*) sleep 0.5; printf '%s\\n' \"${mode#slow:}\"; exit 0;;\n"
              "  cancel) exit 1;;\n"
              "  fail) echo \"(zenity:1): Gtk-WARNING: cannot open display:\" >&2; exit 255;;\n"
              "  hang) exec sleep 30;;\n"
              "esac\n"
              "exit 3\n");
    ::chmod(exe.c_str(), 0755);
    setMode(name, mode);
  }
  void setMode(const std::string& name, const std::string& mode) { writeText(dir.path / (name + ".mode"), mode); }
  bool ran(const std::string& name) const { return fs::exists(dir.path / (name + ".args")); }
  std::vector<std::string> args(const std::string& name) const {
    std::vector<std::string> out;
    std::string all = readText(dir.path / (name + ".args")), one;
    std::stringstream ss(all);
    while (std::getline(ss, one, '\0')) out.push_back(one);
    return out;
  }
};

// Polls until the dialog is no longer pending, at most `limit`.
inline platform::DialogOutcome waitFor(platform::FileDialog& d, std::chrono::milliseconds limit = std::chrono::seconds(10)) {
  auto until = std::chrono::steady_clock::now() + limit;
  platform::DialogOutcome o = d.poll();
  while (o.state == platform::DialogState::Pending && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    o = d.poll();
  }
  return o;
}

// The request an export makes: save, a folder with a space, a suggested name, one filter.
inline platform::FileDialogRequest exportRequest() {
  platform::FileDialogRequest q;
  q.save = true;
  q.title = "beastmaster: Export OBJ";
  q.acceptLabel = "Export";
  q.folder = "/home/artist/My Creatures";
  q.name = "griffin.obj";
  q.filters = {{"OBJ meshes", {"*.obj"}}};
  q.parentWindow = 0x2a00007;
  return q;
}

}  // namespace bm::dialogtest
