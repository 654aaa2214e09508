// Files behind the File menu: save/open round trip, broken documents leave the work alone,
// dirty tracking, autosave and recovery after a crash.
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "app/editor/model/document_files.h"
#include "app/editor/model/file_paths.h"
#include "app/editor/model/part_commands.h"
#include "tests/app/app_test_util.h"

using namespace bm;
using namespace bm::app;
using namespace bm::apptest;

namespace {
struct Fixture : ModelFixture {
  DocumentFile f;
  void build() {
    setPart(m, Slot::Chest, "fixture_box");
    setPart(m, Slot::Neck, "fixture_two");
    setPlacementValues(m, Slot::Neck, {0, 0.2f, 0.3f}, {-20, 0, 0}, 1.25f);
    m.current.doc.connections = {{Slot::Neck, Slot::Chest}};
  }
};
}  // namespace

TEST_CASE("save then open gives the same document, and the file is no longer dirty", "[files]") {
  Fixture x;
  x.build();
  CHECK(isDirty(x.m, x.f));
  CHECK_FALSE(saveDocument(x.m, x.f).ok);  // never saved: needs a name
  fs::path file = x.tmp.path / "c.beast.json";
  REQUIRE(saveDocument(x.m, x.f, file).ok);
  CHECK_FALSE(isDirty(x.m, x.f));
  Document saved = x.m.current.doc;
  EditorModel other;
  other.library = &x.lib.library;
  DocumentFile of;
  REQUIRE(openDocument(other, of, file).ok);
  CHECK(other.current.doc == saved);
  CHECK(of.path == file);
  CHECK_FALSE(isDirty(other, of));
  CHECK_FALSE(other.history.canUndo());
}

TEST_CASE("a broken document or a missing animal gives a message and keeps the work", "[files][robust]") {
  Fixture x;
  x.build();
  EditorSnapshot work = x.m.current;
  fs::path broken = x.tmp.path / "broken.beast.json";
  std::ofstream(broken) << "{ \"format\": \"beastmaster-creature\", \"version\": 1, \"parts\": [ {\"slot\": 3} ] }";
  CommandResult r = openDocument(x.m, x.f, broken);
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("parts[0].slot") != std::string::npos);
  CHECK(x.m.current == work);
  fs::path missing = x.tmp.path / "missing.beast.json";
  std::ofstream(missing) << R"({ "format": "beastmaster-creature", "version": 1, "parts": [ {"slot": "Chest", "animal": "unicorn"} ] })";
  r = openDocument(x.m, x.f, missing);
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("unicorn") != std::string::npos);
  CHECK(x.m.current == work);
  CHECK_FALSE(openDocument(x.m, x.f, x.tmp.path / "nope.beast.json").ok);
  CHECK(x.m.current == work);
  CHECK_FALSE(saveDocument(x.m, x.f, x.tmp.path / "no_dir" / "x" / "c.beast.json").ok);
  CHECK(x.f.path.empty());
}

TEST_CASE("autosave writes only unsaved changes and recovers them after a crash", "[files][autosave]") {
  Fixture x;
  Autosave a;
  a.dir = x.tmp.path / "state";
  CHECK(autosaveIfDue(x.m, x.f, a, 0).empty());
  CHECK_FALSE(pendingRecovery(a));  // nothing unsaved yet
  fs::path file = x.tmp.path / "c.beast.json";
  x.build();
  REQUIRE(saveDocument(x.m, x.f, file).ok);
  setPart(x.m, Slot::Head, "fixture_box");
  REQUIRE(autosaveIfDue(x.m, x.f, a, 10).empty());
  REQUIRE(fs::exists(a.file()));
  // Within the interval nothing is rewritten.
  setPart(x.m, Slot::Tail, "fixture_box");
  fs::remove(a.file());
  CHECK(autosaveIfDue(x.m, x.f, a, 12).empty());
  CHECK_FALSE(fs::exists(a.file()));
  CHECK(autosaveIfDue(x.m, x.f, a, 16).empty());
  REQUIRE(fs::exists(a.file()));
  EditorSnapshot unsaved = x.m.current;

  // "Crash": a new session finds the autosave.
  EditorModel next;
  next.library = &x.lib.library;
  DocumentFile nf;
  auto rec = pendingRecovery(a);
  REQUIRE(rec);
  CHECK(rec->source == file);
  REQUIRE(recover(next, nf, *rec).ok);
  CHECK(next.current.doc == unsaved.doc);
  CHECK(nf.path == file);
  CHECK(isDirty(next, nf));  // recovered work is unsaved until saved
  clearAutosave(a);
  CHECK_FALSE(pendingRecovery(a));
}

TEST_CASE("save keeps the mode of the file it replaces and refuses a read-only one", "[files][write]") {
  Fixture x;
  x.build();
  fs::path file = x.tmp.path / "private.beast.json";
  REQUIRE(saveDocument(x.m, x.f, file).ok);
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  setPlacementValues(x.m, Slot::Neck, {0, 0.1f, 0.3f}, {-20, 0, 0}, 1.25f);
  REQUIRE(saveDocument(x.m, x.f).ok);
  CHECK(fs::status(file).permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read);
  setPlacementValues(x.m, Slot::Neck, {0, 0.3f, 0.3f}, {-20, 0, 0}, 1.25f);
  CommandResult r = saveDocument(x.m, x.f);
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("read-only") != std::string::npos);
  CHECK(isDirty(x.m, x.f));
}

TEST_CASE("save as into an animal library folder is refused and writes nothing", "[files][write]") {
  Fixture x;
  x.build();
  fs::path lib = x.tmp.path / "animals";
  fs::create_directories(lib / "dog");
  fs::path head = lib / "dog" / "Head.json";
  std::ofstream(head) << "the dog's head";
  CommandResult r = saveDocument(x.m, x.f, head, {lib});
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("in the animal library folder") != std::string::npos);
  std::ifstream in(head);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == "the dog's head");
  CHECK(x.f.path.empty());
}

TEST_CASE("autosave writes the document and its source together and leaves no temporary", "[files][autosave]") {
  Fixture x;
  x.build();
  Autosave a;
  a.dir = x.tmp.path / "state";
  REQUIRE(autosaveIfDue(x.m, x.f, a, 100.0, true).empty());
  CHECK(fs::exists(a.file()));
  CHECK(fs::exists(a.sourceFile()));
  for (const auto& e : fs::directory_iterator(a.dir)) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("paths in the status line show the home folder as ~", "[files][paths]") {
  const char* was = std::getenv("HOME");
  const std::string saved = was ? was : "";
  ::setenv("HOME", "/home/ann/", 1);
  CHECK(displayPath("/home/ann/creatures/griffin.beast.json") == "~/creatures/griffin.beast.json");
  CHECK(displayPath("/home/ann") == "~");
  CHECK(displayPath("/home/anna/x.obj") == "/home/anna/x.obj");  // another folder that starts alike
  CHECK(displayPath("/tmp/x.obj") == "/tmp/x.obj");
  ::setenv("HOME", "/", 1);
  CHECK(displayPath("/tmp/x.obj") == "/tmp/x.obj");  // a root home shortens nothing
  if (was) ::setenv("HOME", saved.c_str(), 1);
  else ::unsetenv("HOME");
}
