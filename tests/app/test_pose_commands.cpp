// Pose mode's commands (app/editor/model/pose_commands.h) on a whole dog: a gizmo turn of a joint,
// mirrored onto the other side's joint as its mirror image, spread along a chain, one-click poses
// and Reset pose, each one undo step; exports posed or at rest.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/editor/model/export_commands.h"
#include "app/editor/model/pose_commands.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/stand.h"
#include "engine/skin/skin_stage.h"
#include "io/library.h"

using namespace bm;
using namespace bm::app;

namespace {

const Library& poseAnimals() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

struct Dog {
  EditorModel model;
  std::shared_ptr<const CreatureState> state;
  PoseRig rig;
};

Dog& dog() {
  static Dog d = [] {
    Dog x;
    x.model.library = &poseAnimals();
    REQUIRE(placeWholeAnimal(x.model, "dog").ok);
    x.state = evaluate(poseAnimals(), x.model.current.doc, {}, &skinStage).state;
    REQUIRE(x.state);
    x.rig = makePoseRig(*x.state);
    REQUIRE(x.rig.ok());
    return x;
  }();
  return d;
}

glm::vec3 posedTail(const Rig& rig, const Pose& pose, int j) {
  return glm::vec3(globalTransforms(rig, posedLocals(rig, pose))[std::size_t(j)] * glm::vec4(0, rig.joints[std::size_t(j)].length, 0, 1));
}
glm::vec3 mirrored(glm::vec3 p) { return {-p.x, p.y, p.z}; }

}  // namespace

TEST_CASE("pose commands: mirror joints by side, chains along a tail and a leg", "[app][pose]") {
  const Rig& rig = dog().rig.rig;
  const int lt = rig.find("LtThigh_Femur"), rt = rig.find("RtThigh_Femur");
  REQUIRE(lt >= 0);
  CHECK(mirrorJoint(rig, lt) == rt);
  CHECK(mirrorJoint(rig, rig.find("Chest_LtScapula")) == rig.find("Chest_RtScapula"));
  const int tail = rig.find("Tail_Caudal01");
  CHECK(mirrorJoint(rig, tail) == tail);
  const std::vector<int> tailChain = jointChain(rig, tail);
  CHECK(tailChain.size() > 10);
  for (int j : tailChain) CHECK(rig.joints[std::size_t(j)].slot == Slot::Tail);
  const std::vector<int> leg = jointChain(rig, lt);
  REQUIRE(leg.size() == 3);  // femur, tibia, the foot joint (its toes fork)
  CHECK(rig.joints[std::size_t(leg[1])].slot == Slot::LtLowerLeg);
  CHECK(rig.joints[std::size_t(leg[2])].slot == Slot::LtPes);
}

TEST_CASE("pose commands: a turn mirrored is the mirror image; a chain turn shares the angle", "[app][pose]") {
  const Rig& rig = dog().rig.rig;
  const int lt = rig.find("LtThigh_Femur"), rt = rig.find("RtThigh_Femur");
  // A turn about a slanted axis, so that mirroring has something to flip.
  const glm::quat turn = glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(1, 0.5f, 0.3f)));
  const Pose one = turnedPose(rig, {}, lt, turn, false, false);
  CHECK(one.size() == 1);
  const Pose both = turnedPose(rig, {}, lt, turn, false, true);
  CHECK(both.size() == 2);
  CHECK(glm::length(posedTail(rig, both, lt) - mirrored(posedTail(rig, both, rt))) < 2e-3f);
  CHECK(glm::length(posedTail(rig, both, lt) - posedTail(rig, {}, lt)) > 0.02f);
  // The tail curled along its chain: every caudal turns, by a share of the angle.
  const int tail = rig.find("Tail_Caudal01");
  const Pose curl = turnedPose(rig, {}, tail, glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)), true, true);
  CHECK(curl.size() == jointChain(rig, tail).size());
  for (const auto& [name, e] : curl) CHECK(glm::length(e) < 15.0f);
  // Turning back undoes the turn: the pose is empty again.
  const Pose back = turnedPose(rig, one, lt, glm::inverse(turn), false, false);
  CHECK(back.empty());
}

TEST_CASE("pose commands: one-click poses and Reset pose are undo steps; exports posed or at rest", "[app][pose]") {
  Dog& d = dog();
  EditorModel m = d.model;
  const BodyPlan plan = bodyPlan(d.rig.rig, *d.state, creatureFeet(poseAnimals(), m.current.doc));
  CHECK_FALSE(applyPoseCommand(m, d.rig.rig, plan, PosePreset::WingsSpread).ok);  // a dog has no wings
  const std::size_t before = m.history.undoCount();
  REQUIRE(applyPoseCommand(m, d.rig.rig, plan, PosePreset::Walk).ok);
  CHECK(m.history.undoCount() == before + 1);
  const Pose walk = m.current.doc.pose;
  CHECK(walk.size() > 4);
  REQUIRE(undo(m).ok);
  CHECK(m.current.doc.pose.empty());
  REQUIRE(redo(m).ok);
  CHECK(m.current.doc.pose == walk);
  // Exported posed, the OBJ differs from the one at rest.
  const auto dir = std::filesystem::temp_directory_path() / ("bm_pose_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  io::MeshExportOptions o;
  o.mtl = false;
  REQUIRE(exportDocument(poseAnimals(), m.current.doc, *d.state, ExportFormat::Obj, dir / "posed.obj", o).ok);
  o.posed = false;
  REQUIRE(exportDocument(poseAnimals(), m.current.doc, *d.state, ExportFormat::Obj, dir / "rest.obj", o).ok);
  REQUIRE(exportDocument(poseAnimals(), d.model.current.doc, *d.state, ExportFormat::Obj, dir / "unposed.obj", o).ok);
  auto text = [](const std::filesystem::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(text(dir / "posed.obj") != text(dir / "rest.obj"));
  CHECK(text(dir / "rest.obj") == text(dir / "unposed.obj"));
  std::filesystem::remove_all(dir);
  REQUIRE(resetPose(m).ok);
  CHECK(m.current.doc.pose.empty());
  CHECK_FALSE(resetPose(m).ok);
  REQUIRE(undo(m).ok);
  CHECK(m.current.doc.pose == walk);
}
