// Pose mode (issue 14 item 4; README, "Pose mode"): the Pose menu, the P key, and the view's input
// while posing: the joints drawn over the view, a click selecting the joint nearest the point under
// the pointer, the rotate gizmo at the joint's head turning it (forward kinematics; along its chain
// with Chain on, onto the other side's joint in mirror mode), each turn one undo step.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "app/editor/editor_app.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/pose_commands.h"

namespace bm::app {
namespace {

// Joint lines drawn over the view: thin for every joint, thick for the selected one (pixels).
constexpr float kJointLine = 1.5f, kSelectedJointLine = 4.0f, kJointDot = 3.0f;

GizmoView poseGizmoView(const EditorApp& app) { return {app.view.camera, int(app.view.width), int(app.view.height)}; }

// Each joint's posed head and tail, in creature space.
struct PosedJoints {
  std::vector<glm::vec3> head, tail;
  std::vector<glm::mat4> global;
};

PosedJoints posedJoints(const PoseRig& rig, const Pose& pose) {
  PosedJoints out;
  out.global = globalTransforms(rig.rig, posedLocals(rig.rig, knownJointsOf(rig.rig, pose)));
  for (std::size_t j = 0; j < rig.rig.joints.size(); ++j) {
    out.head.push_back(glm::vec3(out.global[j][3]));
    out.tail.push_back(glm::vec3(out.global[j] * glm::vec4(0, rig.rig.joints[j].length, 0, 1)));
  }
  return out;
}

float distanceToSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float l2 = glm::dot(ab, ab);
  const float t = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

// The joint of part `slot` whose posed bone passes nearest `p` (any joint when the part has none).
int nearestJoint(const PoseRig& rig, const PosedJoints& pj, Slot slot, const glm::vec3& p) {
  int best = -1, bestAny = -1;
  float d = std::numeric_limits<float>::max(), dAny = d;
  for (std::size_t j = 0; j < rig.rig.joints.size(); ++j) {
    if (rig.rig.joints[j].helper()) continue;  // it follows its joint; never turned by hand
    const float e = distanceToSegment(p, pj.head[j], pj.tail[j]);
    if (e < dAny) dAny = e, bestAny = int(j);
    if (rig.rig.joints[j].slot == slot && e < d) d = e, best = int(j);
  }
  return best >= 0 ? best : bestAny;
}

std::string jointSentence(const EditorApp& app, const PoseRig& rig, int j) {
  const RigJoint& r = rig.rig.joints[std::size_t(j)];
  return "joint " + r.name + " (" + partDisplayName(app.model.library, app.model.current.doc, r.slot) +
         (r.bone.empty() ? "" : ", " + r.bone) + ")";
}

Gizmo jointGizmo(const EditorApp& app, const PosedJoints& pj, int j) {
  Gizmo g = app.gizmo;
  g.mode = GizmoMode::Rotate;
  g.centre = pj.head[std::size_t(j)];
  g.axes = glm::mat3(1.0f);
  if (app.gizmo.space == GizmoSpace::Local)
    for (int i = 0; i < 3; ++i) g.axes[i] = glm::normalize(glm::vec3(pj.global[std::size_t(j)][i]));
  return g;
}

void drawJoints(EditorApp& app, const PoseRig& rig, const PosedJoints& pj, int selected) {
  const GizmoView v = poseGizmoView(app);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImVec2 o(app.view.x, app.view.y);
  for (std::size_t j = 0; j < rig.rig.joints.size(); ++j) {
    const auto a = projectToPixel(v, pj.head[j]), b = projectToPixel(v, pj.tail[j]);
    if (!a || !b || rig.rig.joints[j].helper()) continue;
    const bool sel = int(j) == selected;
    const ImU32 col = sel ? IM_COL32(255, 150, 50, 255) : IM_COL32(120, 200, 255, 200);
    dl->AddLine(ImVec2(o.x + a->x, o.y + a->y), ImVec2(o.x + b->x, o.y + b->y), col, sel ? kSelectedJointLine : kJointLine);
    dl->AddCircleFilled(ImVec2(o.x + a->x, o.y + a->y), kJointDot, col);
    app.recordPoint("joint:" + rig.rig.joints[j].name, glm::vec2(o.x, o.y) + 0.5f * (*a + *b));
  }
}

// The gizmo drawn like the part gizmo's rings (viewport.cpp draws its own; this one is the rotate mode).
void drawRings(EditorApp& app, const Gizmo& g, std::optional<GizmoHandle> hot) {
  const GizmoShape shape = gizmoShape(g, poseGizmoView(app));
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImVec2 o(app.view.x, app.view.y);
  const ImU32 colours[3] = {IM_COL32(230, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 130, 240, 255)};
  for (int i = 0; i < 3; ++i) {
    const auto& pts = shape.handles[std::size_t(i)];
    const ImU32 col = hot && int(*hot) == i ? IM_COL32(255, 230, 60, 255) : colours[i];
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      dl->AddLine(ImVec2(o.x + pts[k].x, o.y + pts[k].y), ImVec2(o.x + pts[k + 1].x, o.y + pts[k + 1].y), col, 3.0f);
    if (!pts.empty()) app.recordPoint(std::string("posegizmo:") + "XYZ"[i], glm::vec2(o.x, o.y) + pts[pts.size() / 8]);
  }
}

// A press in the view: on a ring, a turn of the selected joint begins; else the joint under the
// pointer is selected (nothing under it: none).
void pressPose(EditorApp& app, const PoseRig& rig, const PosedJoints& pj, int selected, glm::vec2 at,
               std::optional<GizmoHandle> ring) {
  if (ring && selected >= 0) {
    app.pose.drag = PoseMode::Drag{{jointGizmo(app, pj, selected), *ring, at}, selected, app.model.current.doc.pose,
                                   app.model.current.doc.pose};
    return;
  }
  const GizmoView gv = poseGizmoView(app);
  const auto hit = app.picker.pickPoint(render::rayFromPixel(app.view.camera, at, gv.width, gv.height));
  if (!hit) {
    app.pose.joint.clear();
    app.say("no joint selected: click the creature to select the joint nearest the point");
    return;
  }
  const int j = nearestJoint(rig, pj, hit->first, hit->second);
  app.pose.joint = rig.rig.joints[std::size_t(j)].name;
  app.say("selected " + jointSentence(app, rig, j) + ". Drag a ring of the gizmo to turn it" +
          (app.pose.chain ? " and its chain" : "") + (app.model.mirror ? ", mirrored" : ""));
}

void runPoseDrag(EditorApp& app, const PoseRig& rig, glm::vec2 mouse) {
  ImGuiIO& io = ImGui::GetIO();
  PoseMode::Drag& d = *app.pose.drag;
  const GizmoView gv = poseGizmoView(app);
  const glm::mat4 delta = gizmoDelta(d.drag, gv, mouse, io.KeyCtrl);
  const glm::quat turn = glm::normalize(glm::quat_cast(glm::mat3(delta)));
  d.preview = turnedPose(rig.rig, knownJointsOf(rig.rig, d.base), d.joint, turn, app.pose.chain, app.model.mirror);
  drawRings(app, d.drag.gizmo, d.drag.handle);
  char amount[32];
  std::snprintf(amount, sizeof amount, ": %.1f deg", double(gizmoAmount(d.drag, gv, mouse, io.KeyCtrl)));
  const std::string what = "turn " + rig.rig.joints[std::size_t(d.joint)].name + (app.pose.chain ? " along its chain" : "") +
                           (app.model.mirror ? ", mirrored" : "");
  app.say(what + amount);
  if (io.MouseDown[0]) return;
  const Pose done = d.preview;
  app.pose.drag.reset();
  reportResult(app, setPose(app.model, done, what));
}

}  // namespace

void togglePoseMode(EditorApp& app) {
  app.pose.on = !app.pose.on;
  app.pose.drag.reset();
  app.pose.shownValid = false;  // the rig is made now if it was not
  if (!app.pose.on) return app.say("pose mode off: clicks select parts again");
  const PoseRig* rig = poseRigOf(app);
  if (!rig || !rig->ok()) return app.say("pose mode: the creature has no rig to pose" + (rig ? ": " + rig->error : std::string()), true);
  app.say("pose mode: click the creature to select a joint, drag the gizmo's rings to turn it; Pose menu: one-click poses");
}

void drawPoseMenu(EditorApp& app) {
  bool on = app.pose.on;
  if (ImGui::MenuItem("Pose mode", "P", &on)) togglePoseMode(app);
  app.recordItem("menu:Pose:Mode");
  ImGui::MenuItem("Chain: turn along the joint's chain", nullptr, &app.pose.chain);
  ImGui::MenuItem("Mirror", "M", &app.model.mirror);
  ImGui::Separator();
  const PoseRig* rig = poseRigOf(app);
  const bool rigged = rig && rig->ok();
  if (rigged)
    for (PosePreset p : availablePosePresets(app.pose.plan)) {
      const std::string label(posePresetLabel(p));
      if (ImGui::MenuItem(label.c_str())) reportResult(app, applyPoseCommand(app.model, rig->rig, app.pose.plan, p));
      app.recordItem("menu:Pose:" + std::string(posePresetName(p)));
    }
  if (!rigged) ImGui::TextDisabled("no rig: the creature has no bones");
  ImGui::Separator();
  if (ImGui::MenuItem("Reset pose", nullptr, false, !app.model.current.doc.pose.empty())) reportResult(app, resetPose(app.model));
  app.recordItem("menu:Pose:Reset");
}

bool drawPoseView(EditorApp& app, glm::vec2 mouse, bool free) {
  if (!app.pose.on) return false;
  const PoseRig* rig = poseRigOf(app);
  if (!rig || !rig->ok()) return true;
  const PosedJoints pj = posedJoints(*rig, app.pose.shown);
  const int selected = app.pose.joint.empty() ? -1 : rig->rig.find(app.pose.joint);
  if (selected < 0) app.pose.joint.clear();
  drawJoints(app, *rig, pj, selected);
  if (app.pose.drag) {
    runPoseDrag(app, *rig, mouse);
    return true;
  }
  const GizmoView gv = poseGizmoView(app);
  std::optional<GizmoHandle> hot;
  const Gizmo g = selected >= 0 ? jointGizmo(app, pj, selected) : Gizmo{};
  auto ringAt = [&](glm::vec2 p) -> std::optional<GizmoHandle> {
    if (selected < 0) return std::nullopt;
    const auto h = hitGizmo(g, gv, p);
    return h && *h != GizmoHandle::Centre ? h : std::nullopt;
  };
  if (free) hot = ringAt(mouse);
  for (const EditorApp::MousePress& p : app.leftPresses) {
    const glm::vec2 at = p.at - glm::vec2(app.view.x, app.view.y);
    const bool in = at.x >= 0 && at.y >= 0 && at.x < app.view.width && at.y < app.view.height;
    if (!in || !free || p.alt || app.view.drag != DragKind::None || app.pose.drag) continue;
    pressPose(app, *rig, pj, selected, at, ringAt(at));
  }
  if (selected >= 0 && !app.pose.drag) drawRings(app, g, hot);
  return true;
}

}  // namespace bm::app
