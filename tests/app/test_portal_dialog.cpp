// The desktop portal's file chooser against a fake portal on a private session bus
// (tests/app/fake_portal.py, GLib's D-Bus rather than our sd-bus): the message we send (method,
// parent window, title, every option), the answers (chosen, cancelled, closed), a portal
// without a file chooser, one that quits, one that picks its own request path, closing a
// dialog still open. Hidden tests ([.portal]): CTest runs them under
// `dbus-run-session -- fake_portal.py`.
#include <nlohmann/json.hpp>

#include "app/platform/file_dialog.h"
#include "app/platform/portal_dialog.h"
#include "tests/app/dialog_test_util.h"

using namespace bm;
using namespace bm::dialogtest;
using platform::DialogState;
using Json = nlohmann::json;

namespace {

fs::path portalDir() {
  const char* d = std::getenv("FAKE_PORTAL_DIR");
  if (!d || !*d) FAIL("FAKE_PORTAL_DIR is not set: run these under `dbus-run-session -- tests/app/fake_portal.py`");
  return d;
}

// Tells the fake how to answer the next request.
void plan(const Json& j) { writeText(portalDir() / "next.json", j.dump()); }

Json lastRequest() { return Json::parse(readText(portalDir() / "request.json")); }

std::unique_ptr<platform::FileDialog> startPortal(const platform::FileDialogRequest& q) {
  std::string why;
  auto d = platform::portalBackend()->start(q, why);
  INFO(why);
  REQUIRE(d);
  return d;
}

}  // namespace

TEST_CASE("portal: SaveFile carries the title, the parent window and every option", "[.portal]") {
  plan({{"reply", "handle"}, {"code", 0}, {"uris", {"file:///home/artist/My%20Creatures/griffin%C3%A9.obj"}}, {"delay", 1.0}});
  platform::FileDialogRequest q = exportRequest();
  auto d = startPortal(q);
  auto t0 = std::chrono::steady_clock::now();
  CHECK(d->poll().state == DialogState::Pending);  // the answer comes a second later
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(50));
  platform::DialogOutcome o = waitFor(*d);
  REQUIRE(o.state == DialogState::Chosen);
  CHECK(o.path == "/home/artist/My Creatures/griffiné.obj");

  Json r = lastRequest();
  CHECK(r["method"] == "SaveFile");
  CHECK(r["parent"] == "x11:2a00007");
  CHECK(r["title"] == "beastmaster: Export OBJ");
  const Json& opt = r["options"];
  CHECK(opt["current_name"] == "griffin.obj");
  CHECK(opt["current_folder"]["bytes"] == "/home/artist/My Creatures");
  CHECK(opt["current_folder"]["nul"] == true);
  CHECK(opt["accept_label"] == "Export");
  CHECK(opt["modal"] == true);
  CHECK(opt["filters"] == Json::parse(R"([["OBJ meshes", [[0, "*.obj"]]]])"));
  CHECK(opt["current_filter"] == Json::parse(R"(["OBJ meshes", [[0, "*.obj"]]])"));
  std::string token = opt["handle_token"];
  CHECK(token.find_first_not_of("abcdefghijklmnopqrstuvwxyz_0123456789") == std::string::npos);
}

TEST_CASE("portal: OpenFile has no name, and filters in order", "[.portal]") {
  plan({{"reply", "handle"}, {"code", 0}, {"uris", {"file:///tmp/a.beast.json"}}});
  platform::FileDialogRequest q;
  q.title = "Open";
  q.folder = "/tmp";
  q.name = "ignored for open";
  q.filters = {{"Creature documents", {"*.beast.json"}}, {"All files", {"*"}}};
  platform::DialogOutcome o = waitFor(*startPortal(q));
  CHECK(o.path == "/tmp/a.beast.json");
  Json r = lastRequest();
  CHECK(r["method"] == "OpenFile");
  CHECK(r["parent"] == "");
  CHECK_FALSE(r["options"].contains("current_name"));
  CHECK_FALSE(r["options"].contains("accept_label"));
  CHECK(r["options"]["filters"].size() == 2);
  CHECK(r["options"]["filters"][1][0] == "All files");
}

TEST_CASE("portal: cancelled, or closed some other way, changes nothing", "[.portal]") {
  for (int code : {1, 2}) {
    plan({{"reply", "handle"}, {"code", code}});
    CHECK(waitFor(*startPortal(exportRequest())).state == DialogState::Cancelled);
  }
}

TEST_CASE("portal: an answer with no file, or one not on this computer, fails with why", "[.portal]") {
  plan({{"reply", "handle"}, {"code", 0}, {"uris", Json::array()}});
  platform::DialogOutcome o = waitFor(*startPortal(exportRequest()));
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "the desktop portal answered with no file");
  plan({{"reply", "handle"}, {"code", 0}, {"uris", {"sftp://server/home/a.obj"}}});
  o = waitFor(*startPortal(exportRequest()));
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "not a local file: sftp://server/home/a.obj");
}

TEST_CASE("portal: no file chooser on this desktop hands over to zenity", "[.portal]") {
  plan({{"reply", "error"}});
  FakePrograms fake;
  fake.install("zenity", "choose:/tmp/from zenity.obj");
  std::vector<std::unique_ptr<platform::FileDialogBackend>> b;
  b.push_back(platform::portalBackend());
  b.push_back(platform::zenityBackend(fake.dir.path.string()));
  auto d = platform::startFirstAvailable(std::move(b), exportRequest());
  platform::DialogOutcome o = waitFor(*d);
  CHECK(o.state == DialogState::Chosen);
  CHECK(o.path == "/tmp/from zenity.obj");
  CHECK(d->backend() == "zenity");

  plan({{"reply", "error"}});
  o = waitFor(*startPortal(exportRequest()));
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error.find("the desktop portal has no file dialog here") == 0);
}

TEST_CASE("portal: one that picks its own request path is still heard", "[.portal]") {
  plan({{"reply", "other-handle"}, {"code", 0}, {"uris", {"file:///tmp/old%20portal.png"}}, {"delay", 0.1}});
  platform::DialogOutcome o = waitFor(*startPortal(exportRequest()));
  CHECK(o.state == DialogState::Chosen);
  CHECK(o.path == "/tmp/old portal.png");
}

TEST_CASE("portal: closing a dialog still open asks the portal to close it", "[.portal]") {
  plan({{"reply", "handle"}, {"code", 0}, {"uris", {"file:///tmp/late.obj"}}, {"delay", 5.0}});
  fs::remove(portalDir() / "request.json");
  auto d = startPortal(exportRequest());
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!fs::exists(portalDir() / "request.json") && std::chrono::steady_clock::now() < until) d->poll();
  // Wait until the portal answered the call (the handle is then known), then close.
  for (int i = 0; i < 40; ++i) {
    CHECK(d->poll().state == DialogState::Pending);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  fs::remove(portalDir() / "closed.txt");
  d.reset();
  std::string closed;
  until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (closed.empty() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    closed = readText(portalDir() / "closed.txt");
  }
  Json r = lastRequest();
  std::string sender = r["sender"];
  CHECK(closed == platform::portalRequestPath(sender, r["options"]["handle_token"]) + "\n");
}

TEST_CASE("portal: one that quits before answering fails, so the next backend can show one", "[.portal]") {
  plan({{"reply", "quit"}, {"delay", 0.1}});
  platform::DialogOutcome o = waitFor(*startPortal(exportRequest()));
  CHECK(o.state == DialogState::Failed);
  CHECK(o.error == "the desktop portal quit before answering");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the fake comes back for the next test
}

TEST_CASE("portal: a session bus without a portal is skipped at once", "[.noportal]") {
  std::string why;
  CHECK_FALSE(platform::portalBackend()->start(exportRequest(), why));
  CHECK(why == "no desktop portal on the session bus");
}
