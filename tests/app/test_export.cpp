#include <catch2/catch.hpp>

#include "app/editor/model/export_commands.h"
#include "app_test_util.h"
#include "engine/creature/evaluate.h"
#include "engine/skin/skin_stage.h"

using namespace bm;
using namespace bm::app;
using namespace bm::apptest;

namespace {
Document armAndChest() {
  Document d;
  d.parts = {{Slot::Chest, "fixture_box"}, {Slot::LtUpperArm, "fixture_box"}, {Slot::LtForearm, "fixture_box"}};
  d.parts[2].translate = {0.01f, -0.02f, 0};
  d.connections = {{Slot::LtUpperArm, Slot::Chest}, {Slot::LtForearm, Slot::LtUpperArm}};
  return d;
}
}  // namespace

TEST_CASE("the Export menu writes OBJ, glb, STL, the skeleton and the rig, evaluated with the full skin stage", "[export]") {
  TempDir tmp;
  io::LoadedLibrary lib = io::loadLibrary({fixtureDir()});
  REQUIRE(lib.library.find("fixture_box"));
  Document d = armAndChest();
  Evaluation shown = evaluate(lib.library, d, {}, &skinStageInteractive);
  REQUIRE(shown.state);
  for (auto [format, name] : {std::pair{ExportFormat::Obj, "c.obj"}, std::pair{ExportFormat::Glb, "c.glb"},
                              std::pair{ExportFormat::Stl, "c.stl"}, std::pair{ExportFormat::Skeleton, "s.glb"},
                              std::pair{ExportFormat::Rig, "r.glb"}}) {
    INFO(name);
    CommandResult r = exportDocument(lib.library, d, *shown.state, format, tmp.path / name);
    CHECK(r.ok);
    CHECK(fs::file_size(tmp.path / name) > 100);
  }
  std::string obj = readText(tmp.path / "c.obj");
  CHECK(obj.find("g Chest") != std::string::npos);
  CHECK(obj.find("g LtForearm") != std::string::npos);
  CHECK(readText(tmp.path / "s.glb").find("LtUpperArm/") != std::string::npos);
  CHECK(readText(tmp.path / "r.glb").find("\"JOINTS_0\"") != std::string::npos);
  CHECK(readText(tmp.path / "r.glb").find("LtUpperArm_Humerus") != std::string::npos);
  // A failed export says why and leaves nothing behind.
  CommandResult bad = exportDocument(lib.library, d, *shown.state, ExportFormat::Obj, tmp.path / "missing" / "c.obj");
  CHECK_FALSE(bad.ok);
  CHECK(bad.message.find("missing") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp.path / "missing"));
}
