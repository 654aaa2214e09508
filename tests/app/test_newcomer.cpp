// What a newcomer meets first, without a window: New from animal (every part of one animal,
// connected like the example creatures), the typed-path dialogs' folder listing and written
// path, where File > Open starts, and Connect messages that say what to do next.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "app/editor/model/connect_commands.h"
#include "app/editor/model/file_paths.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/placement.h"
#include "io/document_io.h"
#include "tests/app/app_test_util.h"

using namespace bm;
using namespace bm::app;
using namespace bm::apptest;

namespace {
using Fixture = ModelFixture;

bool has(const std::vector<PartConnection>& v, PartConnection c) { return std::find(v.begin(), v.end(), c) != v.end(); }

void touch(const fs::path& p) { std::ofstream(p) << "{}"; }
}  // namespace

TEST_CASE("New from animal places every part at rest, connected, as one undo step", "[newcomer][whole]") {
  Fixture f;
  setPart(f.m, Slot::Head, "fixture_two");
  EditorSnapshot before = f.m.current;
  CommandResult r = placeWholeAnimal(f.m, "fixture_box");
  REQUIRE(r.ok);
  CHECK(r.message.find("17 parts, 16 connections") != std::string::npos);
  const Document& d = f.m.current.doc;
  REQUIRE(d.parts.size() == 17);
  for (const PartPlacement& p : d.parts) {
    CHECK(p.animal == "fixture_box");
    CHECK(p.translate == glm::vec3(0));
    CHECK(p.scale == 1.0f);
  }
  CHECK(has(d.connections, {Slot::Neck, Slot::Chest}));
  CHECK(has(d.connections, {Slot::Neck, Slot::Head}));  // the neck meets the skull
  CHECK(has(d.connections, {Slot::LtPes, Slot::LtLowerLeg}));
  CHECK(has(d.connections, {Slot::RtThigh, Slot::Abdomen}));
  CHECK(checkDocument(f.lib.library, d).empty());
  // Every part but the chest snaps, and its first connection is the one to its proximal part.
  for (const PartPlacement& p : d.parts) {
    CHECK(p.snap == (p.slot != Slot::Chest));
    if (p.slot == Slot::Chest) continue;
    auto first = std::find_if(d.connections.begin(), d.connections.end(),
                              [&](const PartConnection& c) { return c.out == p.slot || c.in == p.slot; });
    REQUIRE(first != d.connections.end());
    Slot other = first->out == p.slot ? first->in : first->out;
    CHECK(other == *proximalSlot(p.slot));
  }
  Evaluation e = evaluate(f.lib.library, d);
  REQUIRE(e.state);
  CHECK(groupOf(f.m.current, Slot::LtPes).size() == 17);  // one group: a click selects it all

  REQUIRE(undo(f.m).ok);
  CHECK(f.m.current == before);
}

TEST_CASE("New from animal skips the parts the animal lacks and refuses unknown animals", "[newcomer][whole]") {
  Fixture f;
  REQUIRE(placeWholeAnimal(f.m, "fixture_two").ok);  // no tail
  CHECK(f.m.current.doc.parts.size() == 16);
  CHECK_FALSE(f.m.current.doc.find(Slot::Tail));
  CHECK(f.m.current.doc.connections.size() == 15);
  CHECK(checkDocument(f.lib.library, f.m.current.doc).empty());
  EditorSnapshot before = f.m.current;
  CommandResult bad = placeWholeAnimal(f.m, "unicorn");
  CHECK_FALSE(bad.ok);
  CHECK(bad.message.find("unicorn") != std::string::npos);
  CHECK(f.m.current == before);
}

TEST_CASE("New from animal connects like the committed example creatures", "[newcomer][whole]") {
  io::LoadedDocument ex = io::loadDocument(fs::path(BM_TEST_DATA) / "../../assets/examples/long_necked_dog.beast.json");
  REQUIRE_FALSE(io::hasErrors(ex.problems));
  std::vector<Slot> present;
  for (const PartPlacement& p : ex.document.parts) present.push_back(p.slot);
  std::vector<PartConnection> ours = wholeAnimalConnections(present), theirs = ex.document.connections;
  auto key = [](const PartConnection& c) { return std::pair{int(c.out), int(c.in)}; };
  auto less = [&](const PartConnection& a, const PartConnection& b) { return key(a) < key(b); };
  std::sort(ours.begin(), ours.end(), less);
  std::sort(theirs.begin(), theirs.end(), less);
  CHECK(ours == theirs);
}

TEST_CASE("the Open dialog lists the folder's documents and sub-folders", "[newcomer][paths]") {
  TempDir tmp;
  touch(tmp.path / "b.beast.json");
  touch(tmp.path / "a.beast.json");
  touch(tmp.path / "notes.txt");
  touch(tmp.path / ".hidden.beast.json");
  fs::create_directories(tmp.path / "sub");
  for (fs::path typed : {tmp.path, tmp.path / "a.beast.json", tmp.path / "half-typed"}) {
    FolderListing l = listFolder(typed, ".beast.json");
    CHECK(l.error.empty());
    CHECK(l.folder == absolutePath(tmp.path));
    CHECK(l.files == std::vector<fs::path>{"a.beast.json", "b.beast.json"});
    CHECK(l.folders == std::vector<fs::path>{"sub"});
  }
  FolderListing gone = listFolder(tmp.path / "missing" / "x.beast.json", ".beast.json");
  CHECK_FALSE(gone.error.empty());
  CHECK(gone.files.empty());
}

TEST_CASE("Save As and Export write the typed path with its extension, absolute", "[newcomer][paths]") {
  TempDir tmp;
  CHECK(withExtension("griffin", ".beast.json") == "griffin.beast.json");
  CHECK(withExtension("dir/griffin.json", ".beast.json") == "dir/griffin.json");
  CHECK(withExtension("g.beast.json", ".beast.json") == "g.beast.json");
  CHECK(withExtension("out/g", ".obj") == "out/g.obj");
  CHECK(withExtension("g.OBJ.obj", ".obj") == "g.OBJ.obj");
  CHECK(withExtension(tmp.path, ".obj") == tmp.path);  // a folder is not a file name
  CHECK(withExtension("", ".png").empty());
  fs::path a = absolutePath("x/../y.obj");
  CHECK(a.is_absolute());
  CHECK(a == fs::current_path() / "y.obj");
}

TEST_CASE("File > Open starts in the examples beside the animal library", "[newcomer][paths]") {
  TempDir tmp;
  fs::create_directories(tmp.path / "assets" / "animals");
  CHECK(examplesFolder({tmp.path / "assets" / "animals"}).empty());
  fs::create_directories(tmp.path / "assets" / "examples");
  CHECK(examplesFolder({tmp.path / "elsewhere", tmp.path / "assets" / "animals/"}) ==
        absolutePath(tmp.path / "assets" / "examples"));
}

TEST_CASE("File > Open Example lists the shipped examples by name, whatever is open", "[newcomer][paths]") {
  TempDir tmp;
  const fs::path ex = tmp.path / "examples";
  CHECK(listExamples({}).empty());
  CHECK(listExamples(ex).empty());  // no such folder: no menu entries, no error
  fs::create_directories(ex / "sub.beast.json");  // a folder, not a document
  for (const char* f : {"horse_on_cat_legs.beast.json", "griffin.beast.json", "notes.txt"}) std::ofstream(ex / f) << "{}";
  const std::vector<ExampleFile> l = listExamples(ex);
  REQUIRE(l.size() == 2);
  CHECK(l[0].name == "Griffin");
  CHECK(l[0].file == absolutePath(ex / "griffin.beast.json"));
  CHECK(l[1].name == "Horse on cat legs");
  // The repository's own examples are all there.
  const std::vector<ExampleFile> shipped = listExamples(fs::path(BM_ASSETS_DIR) / ".." / "examples");
  CHECK(std::any_of(shipped.begin(), shipped.end(), [](const ExampleFile& e) { return e.name == "Griffin"; }));
}

TEST_CASE("Connect says what to do next when it cannot connect", "[newcomer][connect]") {
  Fixture f;
  CommandResult none = connectSelection(f.m);
  CHECK_FALSE(none.ok);
  CHECK(none.message.find("Shift-click") != std::string::npos);
  for (Slot s : {Slot::Head, Slot::Chest}) setPart(f.m, s, "fixture_box");
  selectPart(f.m, Slot::Head, false);
  CommandResult one = connectSelection(f.m);
  CHECK(one.message.find("Shift-click the part that Head should connect to") != std::string::npos);
  selectPart(f.m, Slot::Chest, true);
  CommandResult apart = connectSelection(f.m);
  CHECK_FALSE(apart.ok);
  CHECK(apart.message.find("It borders Neck: choose an animal for one of them first") != std::string::npos);
  setPart(f.m, Slot::Neck, "fixture_box");
  selectPart(f.m, Slot::Head, false);
  selectPart(f.m, Slot::Chest, true);
  CHECK(connectSelection(f.m).message.find("Shift-click a part it borders instead: Neck") != std::string::npos);
}

TEST_CASE("a part chosen before the part it hangs from snaps onto it when that arrives", "[newcomer][snap]") {
  Fixture f;
  f.m.snapToSocket = true;
  setPart(f.m, Slot::Chest, "fixture_box");
  setPlacementValues(f.m, Slot::Chest, {0.3f, 0.1f, 0}, {0, 25, 0}, 1.0f);
  REQUIRE(setPart(f.m, Slot::Head, "fixture_box").ok);  // no neck yet: nowhere to snap
  CHECK(f.m.current.doc.find(Slot::Head)->translate == glm::vec3(0));
  REQUIRE(setPart(f.m, Slot::Neck, "fixture_box").ok);
  Evaluation e = evaluate(f.lib.library, f.m.current.doc);
  REQUIRE(e.state);
  const PartState* head = e.state->part(Slot::Head);
  const PartState* neck = e.state->part(Slot::Neck);
  BorderFrame hb = borderFrame(head->skin, head->findBorder(Slot::Neck)->loop);
  BorderFrame nb = borderFrame(neck->skin, neck->findBorder(Slot::Head)->loop);
  CHECK(glm::length(hb.centre - nb.centre) < 1e-3f);
  CHECK(glm::dot(hb.normal, nb.normal) < -0.99f);
  // One undo step takes the neck away and puts the head back where it was.
  REQUIRE(undo(f.m).ok);
  CHECK_FALSE(f.m.current.doc.find(Slot::Neck));
  CHECK(f.m.current.doc.find(Slot::Head)->translate == glm::vec3(0));
  // A head the artist placed stays where they put it.
  setPlacementValues(f.m, Slot::Head, {0, 0, 0.2f}, {0, 0, 0}, 1.0f);
  REQUIRE(setPart(f.m, Slot::Neck, "fixture_box").ok);
  CHECK(f.m.current.doc.find(Slot::Head)->translate == glm::vec3(0, 0, 0.2f));
}
