// The desktop file dialogs without a desktop: the command lines built for zenity and kdialog,
// what they print read back, the programs run as children that never make the editor wait, the
// fallback order, and the documents folder read from user-dirs.dirs as xdg-user-dir reads it.
// The portal's messages are tested against a fake portal (test_portal_dialog.cpp).
#include <signal.h>

#include <cerrno>
#include <cstdio>

#include "app/platform/command_dialog.h"
#include "app/platform/file_dialog.h"
#include "app/platform/portal_dialog.h"
#include "app/platform/user_dirs.h"
#include "tests/app/dialog_test_util.h"

using namespace bm;
using namespace bm::dialogtest;
using platform::DialogState;
using Args = std::vector<std::string>;

TEST_CASE("zenity's command line for a save and an open dialog", "[dialogs]") {
  platform::FileDialogRequest q = exportRequest();
  CHECK(platform::zenityArguments("/usr/bin/zenity", q) ==
        Args{"/usr/bin/zenity", "--file-selection", "--save", "--confirm-overwrite", "--title=beastmaster: Export OBJ",
             "--filename=/home/artist/My Creatures/griffin.obj", "--file-filter=OBJ meshes | *.obj", "--modal",
             "--attach=" + std::to_string(0x2a00007)});
  q.save = false;
  q.name.clear();
  q.filters = {{"Creature documents", {"*.beast.json"}}, {"All files", {"*"}}};
  q.parentWindow = 0;
  CHECK(platform::zenityArguments("/usr/bin/zenity", q) ==
        Args{"/usr/bin/zenity", "--file-selection", "--title=beastmaster: Export OBJ", "--filename=/home/artist/My Creatures/",
             "--file-filter=Creature documents | *.beast.json", "--file-filter=All files | *"});
}

TEST_CASE("kdialog's command line for a save and an open dialog", "[dialogs]") {
  platform::FileDialogRequest q = exportRequest();
  q.filters.push_back({"Wavefront", {"*.obj", "*.OBJ"}});
  CHECK(platform::kdialogArguments("/usr/bin/kdialog", q) ==
        Args{"/usr/bin/kdialog", "--title", "beastmaster: Export OBJ", "--getsavefilename",
             "/home/artist/My Creatures/griffin.obj", "OBJ meshes (*.obj)\nWavefront (*.obj *.OBJ)", "--attach",
             std::to_string(0x2a00007)});
  q.save = false;
  q.filters.clear();
  q.parentWindow = 0;
  CHECK(platform::kdialogArguments("/usr/bin/kdialog", q) ==
        Args{"/usr/bin/kdialog", "--title", "beastmaster: Export OBJ", "--getopenfilename", "/home/artist/My Creatures/"});
}

TEST_CASE("what a dialog program printed and its exit status", "[dialogs]") {
  std::string error;
  CHECK(platform::parseChosenPath("/home/a/My Creature.obj\n", error) == fs::path("/home/a/My Creature.obj"));
  CHECK(platform::parseChosenPath("/home/a/../b/x.obj\r\n/second\n", error) == fs::path("/home/b/x.obj"));
  CHECK_FALSE(platform::parseChosenPath("\n", error));
  CHECK(error == "it printed no file name");
  CHECK_FALSE(platform::parseChosenPath("relative/x.obj\n", error));
  CHECK(error.find("not absolute") != std::string::npos);

  platform::DialogOutcome o = platform::commandOutcome("zenity", 0, "/tmp/a b.png\n", "");
  CHECK(o.state == DialogState::Chosen);
  CHECK(o.path == "/tmp/a b.png");
  CHECK(platform::commandOutcome("zenity", 1, "", "").state == DialogState::Cancelled);
  o = platform::commandOutcome("zenity", 255, "", "(zenity): Gtk-WARNING\ncannot open display: :9\n");
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "zenity exited with status 255: cannot open display: :9");
  o = platform::commandOutcome("kdialog", -1, "", "");
  CHECK(o.error == "kdialog was ended by a signal");
  o = platform::commandOutcome("kdialog", 0, "", "");
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "kdialog: it printed no file name");
}

TEST_CASE("dialog programs are found on PATH only when executable", "[dialogs]") {
  TempDir a, b;
  writeText(a.path / "zenity", "not executable");
  writeText(b.path / "zenity", "#!/bin/sh\n");
  ::chmod((b.path / "zenity").c_str(), 0755);
  fs::create_directories(a.path / "kdialog");  // a folder is no program
  std::string path = ":" + a.path.string() + "::" + b.path.string();
  CHECK(platform::findProgram("zenity", path) == b.path / "zenity");
  CHECK(platform::findProgram("kdialog", path).empty());
  CHECK(platform::findProgram("zenity", "").empty());
}

TEST_CASE("zenity runs beside the editor: its arguments, its answer, never a wait", "[dialogs]") {
  FakePrograms fake;
  fake.install("zenity", "slow:/home/artist/My Creatures/griffin2.obj");
  platform::FileDialogRequest q = exportRequest();
  std::string why;
  auto d = platform::zenityBackend(fake.dir.path.string())->start(q, why);
  REQUIRE(d);
  CHECK(d->backend() == "zenity");
  auto t0 = std::chrono::steady_clock::now();
  CHECK(d->poll().state == DialogState::Pending);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(50));  // the program sleeps 500 ms
  platform::DialogOutcome o = waitFor(*d);
  REQUIRE(o.state == DialogState::Chosen);
  CHECK(o.path == "/home/artist/My Creatures/griffin2.obj");
  CHECK(fake.args("zenity") == platform::zenityArguments(fake.dir.path / "zenity", q));
  CHECK(d->poll().state == DialogState::Chosen);  // the outcome stays
}

TEST_CASE("closing a dialog that is still open ends its program", "[dialogs]") {
  FakePrograms fake;
  fake.install("kdialog", "hang");
  std::string why;
  auto d = platform::kdialogBackend(fake.dir.path.string())->start(exportRequest(), why);
  REQUIRE(d);
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!fs::exists(fake.dir.path / "kdialog.pid") && std::chrono::steady_clock::now() < until) {
    CHECK(d->poll().state == DialogState::Pending);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the pid is written, then sleep execs
  pid_t pid = std::stoi(readText(fake.dir.path / "kdialog.pid"));
  REQUIRE(::kill(pid, 0) == 0);
  auto t0 = std::chrono::steady_clock::now();
  d.reset();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
  CHECK(::kill(pid, 0) == -1);
  CHECK(errno == ESRCH);  // ended and reaped, no zombie left
}

TEST_CASE("a failed dialog hands over to the next; a cancel ends the chain", "[dialogs]") {
  FakePrograms fake;
  fake.install("zenity", "fail");
  fake.install("kdialog", "choose:/tmp/chosen by kdialog.stl");
  auto chain = [&] {
    std::vector<std::unique_ptr<platform::FileDialogBackend>> b;
    b.push_back(platform::zenityBackend(fake.dir.path.string()));
    b.push_back(platform::kdialogBackend(fake.dir.path.string()));
    return platform::startFirstAvailable(std::move(b), exportRequest());
  };
  auto d = chain();
  platform::DialogOutcome o = waitFor(*d);
  CHECK(o.state == DialogState::Chosen);
  CHECK(o.path == "/tmp/chosen by kdialog.stl");
  CHECK(fake.ran("zenity"));

  fs::remove(fake.dir.path / "kdialog.args");
  fake.setMode("zenity", "cancel");
  d = chain();
  CHECK(waitFor(*d).state == DialogState::Cancelled);
  CHECK_FALSE(fake.ran("kdialog"));

  fake.setMode("zenity", "fail");
  fake.setMode("kdialog", "fail");
  o = waitFor(*chain());
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "zenity exited with status 255: (zenity:1): Gtk-WARNING: cannot open display:; "
                   "kdialog exited with status 255: (zenity:1): Gtk-WARNING: cannot open display:");
}

namespace {

// A backend of the test's own: records that it was tried, then cannot start, fails, or chooses.
struct ScriptedBackend : platform::FileDialogBackend {
  enum Does { CannotStart, Fails, Chooses };
  std::string label;
  Does does;
  std::vector<std::string>* tried;
  ScriptedBackend(std::string l, Does d, std::vector<std::string>* t) : label(std::move(l)), does(d), tried(t) {}
  struct Dialog : platform::FileDialog {
    platform::DialogOutcome outcome;
    std::string label;
    platform::DialogOutcome poll() override { return outcome; }
    std::string backend() const override { return label; }
  };
  std::string name() const override { return label; }
  std::unique_ptr<platform::FileDialog> start(const platform::FileDialogRequest&, std::string& why) const override {
    tried->push_back(label);
    if (does == CannotStart) {
      why = label + " is not here";
      return nullptr;
    }
    auto d = std::make_unique<Dialog>();
    d->label = label;
    d->outcome.state = does == Fails ? DialogState::Failed : DialogState::Chosen;
    d->outcome.error = does == Fails ? label + " broke" : "";
    d->outcome.path = "/chosen/by/" + label;
    return d;
  }
};

}  // namespace

TEST_CASE("the fallback order: the portal, then the programs, KDE's first on KDE", "[dialogs]") {
  auto names = [](const std::string& desktop) {
    std::vector<std::string> n;
    for (const auto& b : platform::desktopBackends({"/usr/bin", desktop})) n.push_back(b->name());
    return n;
  };
  CHECK(names("GNOME") == Args{"the desktop portal", "zenity", "kdialog"});
  CHECK(names("") == Args{"the desktop portal", "zenity", "kdialog"});
  CHECK(names("KDE") == Args{"the desktop portal", "kdialog", "zenity"});
  CHECK(names("ubuntu:KDE") == Args{"the desktop portal", "kdialog", "zenity"});
  CHECK(names("KDEX") == Args{"the desktop portal", "zenity", "kdialog"});

  std::vector<std::string> tried;
  std::vector<std::unique_ptr<platform::FileDialogBackend>> b;
  b.push_back(std::make_unique<ScriptedBackend>("portal", ScriptedBackend::CannotStart, &tried));
  b.push_back(std::make_unique<ScriptedBackend>("first", ScriptedBackend::Fails, &tried));
  b.push_back(std::make_unique<ScriptedBackend>("second", ScriptedBackend::Chooses, &tried));
  b.push_back(std::make_unique<ScriptedBackend>("never", ScriptedBackend::Chooses, &tried));
  auto d = platform::startFirstAvailable(std::move(b), {});
  platform::DialogOutcome o = d->poll();
  CHECK(o.state == DialogState::Chosen);
  CHECK(o.path == "/chosen/by/second");
  CHECK(d->backend() == "second");
  CHECK(tried == Args{"portal", "first", "second"});

  std::vector<std::unique_ptr<platform::FileDialogBackend>> none;
  none.push_back(std::make_unique<ScriptedBackend>("portal", ScriptedBackend::CannotStart, &tried));
  none.push_back(std::make_unique<ScriptedBackend>("zenity", ScriptedBackend::Fails, &tried));
  o = platform::startFirstAvailable(std::move(none), {})->poll();
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "portal is not here; zenity broke");
  CHECK(platform::startFirstAvailable({}, {})->poll().state == DialogState::Failed);
}

TEST_CASE("with no desktop at all every backend says why and none starts", "[dialogs]") {
  TempDir empty;
  ScopedEnv bus("DBUS_SESSION_BUS_ADDRESS", "unix:path=" + (empty.path / "no-bus").string());
  std::string why;
  CHECK_FALSE(platform::portalBackend()->start(exportRequest(), why));
  CHECK(why.rfind("no session bus", 0) == 0);
  platform::DialogOutcome o =
      platform::startFirstAvailable(platform::desktopBackends({empty.path.string(), "GNOME"}), exportRequest())->poll();
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error.find("; zenity is not installed; kdialog is not installed") != std::string::npos);
}

TEST_CASE("portal request paths and the file URIs it answers with", "[dialogs]") {
  CHECK(platform::portalRequestPath(":1.42", "beastmaster_7_1") ==
        "/org/freedesktop/portal/desktop/request/1_42/beastmaster_7_1");
  std::string error;
  CHECK(platform::pathFromFileUri("file:///home/a/My%20Creature%C3%A9.obj", error) == fs::path("/home/a/My Creatureé.obj"));
  CHECK(platform::pathFromFileUri("file://localhost/tmp/100%25.png", error) == fs::path("/tmp/100%.png"));
  CHECK_FALSE(platform::pathFromFileUri("sftp://host/tmp/a.obj", error));
  CHECK(error.find("not a local file") != std::string::npos);
  CHECK_FALSE(platform::pathFromFileUri("file://otherhost/tmp/a.obj", error));
  CHECK_FALSE(platform::pathFromFileUri("file:///tmp/a%2", error));
  CHECK_FALSE(platform::pathFromFileUri("file:///tmp/a%00b", error));
  CHECK(error.find("bad %-escape") != std::string::npos);
}

TEST_CASE("user-dirs.dirs lines: $HOME-relative or absolute, escapes, comments, the last wins", "[dialogs][user-dirs]") {
  const fs::path home = "/home/artist";
  auto parse = [&](const std::string& text) { return platform::parseUserDir(text, "XDG_DOCUMENTS_DIR", home); };
  CHECK(parse("XDG_DOCUMENTS_DIR=\"$HOME/Dokumente\"\n") == fs::path("/home/artist/Dokumente"));
  CHECK(parse("# comment\nXDG_DESKTOP_DIR=\"$HOME/Desktop\"\n  XDG_DOCUMENTS_DIR = \"/data/docs/\"\n") == fs::path("/data/docs"));
  CHECK(parse("XDG_DOCUMENTS_DIR=\"$HOME/\"\n") == home);  // the folder turned off: the home folder
  CHECK(parse("XDG_DOCUMENTS_DIR=\"$HOME/My \\\"Work\\\"\"\n") == fs::path("/home/artist/My \"Work\""));
  CHECK(parse("XDG_DOCUMENTS_DIR=\"$HOME/a\"\nXDG_DOCUMENTS_DIR=\"$HOME/b\"\n") == fs::path("/home/artist/b"));
  CHECK_FALSE(parse("XDG_DOCUMENTS_DIR=\"Documents\"\n"));         // relative: not allowed
  CHECK_FALSE(parse("XDG_DOCUMENTS_DIR=\"$HOMEWORK/x\"\n"));       // not $HOME
  CHECK_FALSE(parse("XDG_DOCUMENTS_DIR=\"$HOME/unterminated\n"));  // no closing quote
  CHECK_FALSE(parse("#XDG_DOCUMENTS_DIR=\"$HOME/x\"\n"));
  CHECK_FALSE(parse("XDG_DOCUMENTS_DIRX=\"$HOME/x\"\n"));
}

namespace {

// What the desktop's own tool says, run with the same HOME and XDG_CONFIG_HOME.
std::string xdgUserDir(const char* which) {
  std::string cmd = std::string("env -u XDG_DOCUMENTS_DIR xdg-user-dir ") + which;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  REQUIRE(::pclose(p) == 0);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  while (out.size() > 1 && out.back() == '/') out.pop_back();  // "$HOME/" names the same folder as $HOME
  return out;
}

}  // namespace

TEST_CASE("the documents folder is the one xdg-user-dir names", "[dialogs][user-dirs]") {
  TempDir home("bm home");
  ScopedEnv h("HOME", home.path.string());
  ScopedEnv c("XDG_CONFIG_HOME", std::nullopt);
  fs::create_directories(home.path / ".config");
  const std::string files[] = {
      "XDG_DOCUMENTS_DIR=\"$HOME/Dokumente\"\n",
      "XDG_DESKTOP_DIR=\"$HOME/Desktop\"\nXDG_DOCUMENTS_DIR=\"$HOME/My Documents\"\n",
      "# written by xdg-user-dirs-update\nXDG_DOCUMENTS_DIR=\"$HOME/\"\n",
      "XDG_DOCUMENTS_DIR=\"" + (home.path / "elsewhere").string() + "\"\n",
      "XDG_DOCUMENTS_DIR=\"$HOME/a\"\nXDG_DOCUMENTS_DIR=\"$HOME/b/c\"\n",
  };
  for (const std::string& f : files) {
    writeText(home.path / ".config" / "user-dirs.dirs", f);
    INFO(f);
    CHECK(platform::documentsFolder() == fs::path(xdgUserDir("DOCUMENTS")));
  }
  // $XDG_CONFIG_HOME moves the file.
  TempDir config;
  ScopedEnv c2("XDG_CONFIG_HOME", config.path.string());
  writeText(config.path / "user-dirs.dirs", "XDG_DOCUMENTS_DIR=\"$HOME/from config home\"\n");
  CHECK(platform::documentsFolder() == home.path / "from config home");
  CHECK(platform::documentsFolder() == fs::path(xdgUserDir("DOCUMENTS")));
}

TEST_CASE("no user-dirs.dirs: ~/Documents, made when first written to, else the home folder", "[dialogs][user-dirs]") {
  TempDir home;
  ScopedEnv h("HOME", home.path.string());
  ScopedEnv c("XDG_CONFIG_HOME", std::nullopt);
  CHECK(platform::documentsFolder() == home.path / "Documents");
  CHECK_FALSE(fs::exists(home.path / "Documents"));  // asking makes nothing
  CHECK(platform::documentsFolderForWriting() == home.path / "Documents");
  CHECK(fs::is_directory(home.path / "Documents"));
  fs::remove(home.path / "Documents");
  writeText(home.path / "Documents", "a file in the way");
  CHECK(platform::documentsFolderForWriting() == home.path);
}
