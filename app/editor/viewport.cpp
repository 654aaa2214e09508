// The 3D view's input: navigation (navigation.h), picking by Embree ray (a click selects the part,
// a double-click its whole connected group, Shift or Ctrl adds; a click on nothing clears, a
// Shift- or Ctrl-click on nothing keeps the selection; the part under the cursor is highlighted),
// Shift-drag on a part (it alone moves, its connections re-run), and our gizmo (model/gizmo.h),
// drawn with the ImGui foreground draw list over the rendered scene.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/editor_app.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/part_commands.h"
#include "engine/creature/proportions.h"
#include "engine/text.h"

namespace bm::app {
namespace {

// A Shift-press on a part becomes a drag of that part once the pointer moves this far (pixels);
// less is a click (a hand's click wanders a pixel or two).
constexpr float kDragPixels = 4;

GizmoView gizmoView(const EditorApp& app) {
  return {app.view.camera, int(app.view.width), int(app.view.height)};
}

// The gizmo sits at the mean pivot of the first selected item's parts; local axes are the
// clicked part's rotation.
bool placeGizmo(EditorApp& app) {
  if (!app.shown || app.model.selection.empty()) return false;
  auto groups = selectionGroups(app.model);
  glm::vec3 c(0);
  int n = 0;
  for (Slot s : groups[0])
    if (const PartState* p = app.shown->part(s)) {
      c += p->pivot;
      ++n;
    }
  if (n == 0) return false;
  app.gizmo.centre = c / float(n);
  app.gizmo.axes = glm::mat3(1.0f);
  if (app.gizmo.space == GizmoSpace::Local)
    if (const PartState* p = app.shown->part(app.model.selection[0].part)) {
      glm::mat3 m(p->placement);
      for (int i = 0; i < 3; ++i) app.gizmo.axes[i] = glm::normalize(m[i]);
    }
  return true;
}

void drawGizmo(EditorApp& app, const Gizmo& g, std::optional<GizmoHandle> hot) {
  GizmoShape shape = gizmoShape(g, gizmoView(app));
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImVec2 o(app.view.x, app.view.y);
  const ImU32 colours[4] = {IM_COL32(230, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 130, 240, 255),
                            IM_COL32(235, 235, 235, 255)};
  for (int i = 0; i < 4; ++i) {
    const auto& pts = shape.handles[i];
    if (pts.empty()) continue;
    ImU32 col = hot && int(*hot) == i ? IM_COL32(255, 230, 60, 255) : colours[i];
    if (i == 3) {
      if (g.mode == GizmoMode::Rotate) continue;
      ImVec2 c(o.x + pts[0].x, o.y + pts[0].y);
      float r = g.mode == GizmoMode::Scale ? 9.0f : 7.0f;
      dl->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), col);
      continue;
    }
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      dl->AddLine(ImVec2(o.x + pts[k].x, o.y + pts[k].y), ImVec2(o.x + pts[k + 1].x, o.y + pts[k + 1].y), col, 3.0f);
    if (g.mode != GizmoMode::Rotate) {
      ImVec2 tip(o.x + pts.back().x, o.y + pts.back().y);
      if (g.mode == GizmoMode::Translate) dl->AddCircleFilled(tip, 6.0f, col);
      else dl->AddRectFilled(ImVec2(tip.x - 5, tip.y - 5), ImVec2(tip.x + 5, tip.y + 5), col);
    }
    glm::vec2 mid = pts.size() > 2 ? pts[pts.size() / 8] : pts[0] * 0.3f + pts.back() * 0.7f;
    app.recordPoint(std::string("gizmo:") + "XYZ"[i], glm::vec2(o.x, o.y) + mid);
  }
}

// The length handle (Scale mode, one part selected; issue 13 item 2): a diamond past the part's
// far end on its axis, dragged along it to make the part longer or shorter.
struct LengthHandle {
  Slot slot = Slot::Neck;
  glm::vec2 start{0}, end{0}, at{0};  // view pixels: the part's axis, and the handle
};
constexpr float kLengthHandleOffset = 22;  // pixels past the part's end: clear of its skin and the gizmo's centre
constexpr float kLengthHandleHit = 9;      // pixels from the handle's centre that take it (the diamond is 6.5)

std::optional<LengthHandle> lengthHandle(const EditorApp& app) {
  if (app.gizmo.mode != GizmoMode::Scale || !app.shown || app.model.selection.empty()) return std::nullopt;
  const Selected& first = app.model.selection[0];
  if (first.group || !takesProportions(first.part)) return std::nullopt;
  const PartState* p = app.shown->part(first.part);
  if (!p) return std::nullopt;
  const PartAxis axis = partAxisEnds(*p);
  const GizmoView v = gizmoView(app);
  const auto a = projectToPixel(v, axis.start), b = projectToPixel(v, axis.end);
  if (!a || !b || !(glm::length(*b - *a) > kLengthHandleHit)) return std::nullopt;
  return LengthHandle{first.part, *a, *b, *b + glm::normalize(*b - *a) * kLengthHandleOffset};
}

void drawLengthHandle(EditorApp& app, const LengthHandle& h, bool hot) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImU32 col = hot ? IM_COL32(255, 240, 150, 255) : IM_COL32(240, 200, 60, 255);
  const ImVec2 e(app.view.x + h.end.x, app.view.y + h.end.y), c(app.view.x + h.at.x, app.view.y + h.at.y);
  dl->AddLine(e, c, col, 2.0f);
  const float r = hot ? 8.0f : 6.5f;
  dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), col);
  app.recordPoint("gizmo:length", glm::vec2(c.x, c.y));
}

void startLengthDrag(EditorApp& app, const LengthHandle& h, glm::vec2 mouse) {
  const PartPlacement* p = app.model.current.doc.find(h.slot);
  if (!p) return;
  ActiveDrag d;
  d.drag = {app.gizmo, GizmoHandle::Centre, mouse};
  d.base = app.model.current;
  d.slots = {h.slot};
  d.live = true;
  d.length = ActiveDrag::Length{p->length, p->length, h.start, h.end};
  app.activeDrag = d;
}

// A running length drag: the factor follows the pointer along the axis, the evaluation previews it
// (scene.cpp), and the release commits one undo step.
void runLengthDrag(EditorApp& app, glm::vec2 mouse) {
  ImGuiIO& io = ImGui::GetIO();
  ActiveDrag& d = *app.activeDrag;
  ActiveDrag::Length& l = *d.length;
  l.now = lengthDragFactor(l.from, l.axisStart, l.axisEnd, d.drag.startMouse, mouse, io.KeyCtrl);
  const Slot slot = d.slots[0];
  if (io.MouseDown[0]) {
    if (const auto h = lengthHandle(app)) drawLengthHandle(app, *h, true);
    app.say("lengthening " + partDisplayName(app.model.library, d.base.doc, slot) + ": x" + formatFixed(l.now, 2) +
            " (Ctrl snaps to x" + formatFixed(kSnapLength, 2) + ")");
    return;
  }
  const float now = l.now;
  app.activeDrag.reset();
  const PartPlacement* p = app.model.current.doc.find(slot);
  reportResult(app, setProportions(app.model, slot, now, p ? p->thickness : 1.0f));
}

// Test hook: for every part a window pixel whose ray hits that part, away from the gizmo's handles.
void recordPartPoints(EditorApp& app, bool haveGizmo) {
  if (app.options.layoutFile.empty() || !app.shown) return;
  GizmoView v = gizmoView(app);
  for (Slot s : allPartSlots()) {
    const PartState* p = app.shown->part(s);
    if (!p || p->skin.positions.empty()) continue;
    glm::vec3 centroid(0);
    for (const glm::vec3& q : p->skin.positions) centroid += q;
    centroid /= float(p->skin.positions.size());
    std::size_t step = std::max<std::size_t>(1, p->skin.positions.size() / 40);
    for (std::size_t i = 0; i <= p->skin.positions.size(); i += step) {
      glm::vec3 q = i == 0 ? centroid : 0.6f * p->skin.positions[i - 1] + 0.4f * centroid;
      auto px = projectToPixel(v, q);
      if (!px || px->x < 2 || px->y < 2 || px->x > v.width - 2 || px->y > v.height - 2) continue;
      if (haveGizmo && hitGizmo(app.gizmo, v, *px)) continue;
      if (app.picker.pick(render::rayFromPixel(v.camera, *px, v.width, v.height)) == s) {
        app.recordPoint("part:" + std::string(slotName(s)), *px + glm::vec2(app.view.x, app.view.y));
        break;
      }
    }
  }
}

// View > Balance: the support polygon on the ground (green when the centre of mass is over it,
// orange when not) and the centre of mass with a plumb line down to the ground.
void drawBalance(EditorApp& app) {
  if (!app.view.showBalance || !app.advice || app.activeDrag) return;
  const Balance& b = app.advice->balance;
  const GizmoView v = gizmoView(app);
  const ImVec2 o(app.view.x, app.view.y);
  const auto at = [&](const glm::vec3& p) -> std::optional<ImVec2> {
    const auto px = projectToPixel(v, p);
    if (!px) return std::nullopt;
    return ImVec2(o.x + px->x, o.y + px->y);
  };
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const bool over = b.margin && *b.margin >= 0;
  const ImU32 colour = over ? IM_COL32(60, 200, 90, 255) : IM_COL32(245, 140, 40, 255);
  std::vector<ImVec2> ring;
  for (const glm::vec3& p : b.support)
    if (auto q = at(p)) ring.push_back(*q);
  if (ring.size() >= 2) dl->AddPolyline(ring.data(), int(ring.size()), colour, ImDrawFlags_Closed, 2.5f);
  const float ground = b.support.empty() ? b.centreOfMass.y : b.support.front().y;
  const auto top = at(b.centreOfMass), foot = at(glm::vec3(b.centreOfMass.x, ground, b.centreOfMass.z));
  if (top && foot) dl->AddLine(*top, *foot, colour, 1.5f);
  if (foot) dl->AddCircle(*foot, 5.0f, colour, 16, 2.0f);
  if (top) {
    dl->AddCircleFilled(*top, 6.0f, colour);
    app.recordPoint("balance:centre", glm::vec2(top->x, top->y));
  }
}

// An empty document is not a blank screen: say how to start, centred in the view.
void drawEmptyHint(EditorApp& app) {
  if (!app.model.current.doc.parts.empty()) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const char* lines[] = {"Pick an animal for each slot on the left, or File > Open an example",
                         "(or start from a whole animal: From a whole animal, top right of the parts, or File > New from animal)"};
  float y = app.view.y + app.view.height * 0.5f - 16;
  for (int i = 0; i < 2; ++i) {
    ImVec2 size = ImGui::CalcTextSize(lines[i]);
    ImVec2 at(app.view.x + (app.view.width - size.x) * 0.5f, y);
    dl->AddText(at, i == 0 ? IM_COL32(225, 225, 225, 255) : IM_COL32(150, 150, 155, 255), lines[i]);
    y += size.y + 8;
  }
  app.recordPoint("hint", glm::vec2(app.view.x + app.view.width * 0.5f, app.view.y + app.view.height * 0.5f));
}

// A left press in the view that no navigation took: a gizmo handle starts its drag; on a part a
// plain press selects it (the second of a double-click its group), a Shift or Ctrl press waits for
// the release or a drag; on nothing a plain press clears and says so, Shift or Ctrl keeps.
void pressInView(EditorApp& app, glm::vec2 mouse, std::optional<GizmoHandle> hot, const EditorApp::MousePress& press) {
  const GizmoView gv = gizmoView(app);
  // The second press of a double-click is on the part the first selected, even where that part's
  // gizmo has just appeared.
  if (hot && !press.doubleClick && !app.model.selection.empty()) {
    ActiveDrag d;
    d.drag = {app.gizmo, *hot, mouse};
    d.base = app.model.current;
    const Selected first = app.model.selection[0];
    // Shift on a handle: the clicked part alone, as Shift-drag on the part does.
    d.slots = press.shift ? std::vector<Slot>{first.part} : selectionGroups(app.model)[0];
    d.live = (press.shift || !first.group) && dragTouchesConnections(app.model.current, d.slots);
    app.activeDrag = d;
    return;
  }
  const bool add = press.shift || press.ctrl;
  const auto hit = app.picker.pickPoint(render::rayFromPixel(app.view.camera, mouse, gv.width, gv.height));
  if (!hit) {
    if (add) {
      if (!app.model.selection.empty()) app.say("nothing under the cursor: the selection is kept");
      return;
    }
    if (app.model.selection.empty()) return;
    const std::size_t n = selectedPartCount(app.model);
    clearSelection(app.model);
    app.say("selection cleared (" + std::to_string(n) + (n == 1 ? " part" : " parts") +
            "): the click met no part. Shift-click adds, and a Shift-click on nothing keeps the selection");
    return;
  }
  if (press.doubleClick) {
    selectGroup(app.model, hit->first, add);
  } else if (add) {
    app.view.press = PendingPress{mouse, hit->first, hit->second, press.shift};
    return;
  } else {
    selectPart(app.model, hit->first, false);
  }
  std::string msg = selectionSentence(app.model);
  if (app.model.selection.size() == 1)
    msg += app.model.selection[0].group ? ". Drag the gizmo to move them together"
                                        : ". Double-click selects its group; Shift-click a neighbour to connect to it";
  app.say(msg);
}

// A waiting Shift/Ctrl press: released, it adds (or removes) its part; Shift and moved, it drags
// the part in the view plane through the point pressed, alone, its connections re-running.
void followPress(EditorApp& app, glm::vec2 mouse, bool released) {
  if (!app.view.press) return;
  const PendingPress p = *app.view.press;
  if (released || !ImGui::GetIO().MouseDown[0]) {
    app.view.press.reset();
    selectPart(app.model, p.part, true);
    app.say(selectionSentence(app.model));
    return;
  }
  if (!p.shift || glm::length(mouse - p.at) < kDragPixels) return;
  app.view.press.reset();
  ActiveDrag d;
  Gizmo plane;
  plane.mode = GizmoMode::Translate;
  plane.centre = p.point;
  d.drag = {plane, GizmoHandle::Centre, p.at};
  d.base = app.model.current;
  d.slots = {p.part};
  d.live = dragTouchesConnections(app.model.current, d.slots);
  d.onPart = true;
  app.activeDrag = d;
}

// What the status line says while a drag runs.
std::string dragStatus(const EditorApp& app, const ActiveDrag& d, float amount) {
  const char* unit = d.drag.gizmo.mode == GizmoMode::Translate ? " m" : d.drag.gizmo.mode == GizmoMode::Rotate ? " deg" : "x";
  const char* doing = d.drag.gizmo.mode == GizmoMode::Translate ? "moving" : d.drag.gizmo.mode == GizmoMode::Rotate ? "rotating" : "scaling";
  char buf[64];
  std::snprintf(buf, sizeof buf, ": %.3f%s", double(amount), unit);
  std::string out = std::string(doing) + " " + partDisplayName(app.model.library, d.base.doc, d.slots[0]) +
                    (d.slots.size() > 1 ? " and " + std::to_string(d.slots.size() - 1) + " connected" : "") + buf;
  if (d.live)
    out += app.lastEvaluationMs <= EditorApp::kFrameBudgetMs ? ", re-connecting live (every frame)"
                                                             : ", re-connecting on release (an evaluation takes longer than a frame)";
  return out;
}

// A running drag: preview, status, and on release one undo step.
void runDrag(EditorApp& app, glm::vec2 mouse) {
  ImGuiIO& io = ImGui::GetIO();
  const GizmoView gv = gizmoView(app);
  ActiveDrag& d = *app.activeDrag;
  if (d.length) return runLengthDrag(app, mouse);
  d.delta = gizmoDelta(d.drag, gv, mouse, io.KeyCtrl);
  if (!d.onPart) {
    Gizmo moved = d.drag.gizmo;
    moved.centre = glm::vec3(d.delta * glm::vec4(moved.centre, 1.0f));
    drawGizmo(app, moved, d.drag.handle);
  }
  const float amount = d.onPart || (d.drag.handle == GizmoHandle::Centre && d.drag.gizmo.mode == GizmoMode::Translate)
                           ? glm::length(glm::vec3(d.delta[3]))
                           : gizmoAmount(d.drag, gv, mouse, io.KeyCtrl);
  app.say(dragStatus(app, d, amount));
  if (io.MouseDown[0]) return;
  const char* what = d.drag.gizmo.mode == GizmoMode::Translate ? "move" : d.drag.gizmo.mode == GizmoMode::Rotate ? "rotate" : "scale";
  EditorSnapshot next = transformedSnapshot(d.base, *app.model.library, d.slots, d.delta, app.model.mirror, app.shown.get());
  std::string label = std::string(what) + " " + partDisplayName(app.model.library, d.base.doc, d.slots[0]) +
                      (d.slots.size() > 1 ? " and " + std::to_string(d.slots.size() - 1) + " connected" : "");
  app.activeDrag.reset();
  if (commit(app.model, std::move(next), label)) app.say(label);
}

// The view's rectangle between the panels, in points and in framebuffer pixels.
void layoutView(EditorApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  const float right = app.view.showOutliner ? Layout::kOutlinerWidth : 0.0f;
  app.view.x = Layout::kPanelWidth;
  app.view.y = Layout::kMenuHeight;
  app.view.width = std::max(1.0f, io.DisplaySize.x - Layout::kPanelWidth - right);
  app.view.height = std::max(1.0f, io.DisplaySize.y - Layout::kMenuHeight - Layout::kStatusHeight);
  float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  app.view.viewport = {int(app.view.x * sx), int(Layout::kStatusHeight * sy), int(app.view.width * sx),
                       int(app.view.height * sy)};
}

// Camera navigation: it owns Alt (Maya) and the middle button (Blender), so it goes first.
void navigate(EditorApp& app, glm::vec2 mouse, bool free) {
  ImGuiIO& io = ImGui::GetIO();
  MouseButtons b{io.MouseDown[0], io.MouseDown[2], io.MouseDown[1]};
  Modifiers mods{io.KeyAlt, io.KeyShift, io.KeyCtrl};
  if (app.view.drag == DragKind::None && free && !app.activeDrag && !app.view.press &&
      (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)))
    app.view.drag = dragKindFor(app.view.navigation, b, mods);
  if (!b.left && !b.middle && !b.right) app.view.drag = DragKind::None;
  if (app.view.drag != DragKind::None) {
    applyDrag(app.view.camera, app.view.drag, mouse - app.view.lastMouse, int(app.view.height));
    app.view.autoFrame = false;  // the artist took the camera
  }
  if (free && io.MouseWheel != 0.0f) {
    applyWheel(app.view.camera, io.MouseWheel);
    app.view.autoFrame = false;
  }
  app.view.lastMouse = mouse;
}

}  // namespace

void drawViewport(EditorApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  layoutView(app);
  if (app.pickerStale && app.shown) {
    app.picker.rebuild(*app.shown, app.view.options.xray);
    app.pickerStale = false;
  }

  glm::vec2 mouse(io.MousePos.x - app.view.x, io.MousePos.y - app.view.y);
  bool inside = mouse.x >= 0 && mouse.y >= 0 && mouse.x < app.view.width && mouse.y < app.view.height;
  bool free = inside && !io.WantCaptureMouse && !app.question && app.pathDialog.empty();
  GizmoView gv = gizmoView(app);
  navigate(app, mouse, free);

  // Pose mode takes the clicks and the gizmo for the joints (pose_mode.cpp).
  if (drawPoseView(app, mouse, free)) {
    app.view.hoverInView.reset();
    if (!app.options.layoutFile.empty()) app.layout["view"] = {app.view.x, app.view.y, app.view.width, app.view.height};
    drawEmptyHint(app);
    return;
  }

  bool haveGizmo = placeGizmo(app);
  const std::optional<LengthHandle> lh = app.activeDrag ? std::nullopt : lengthHandle(app);
  auto onLength = [&](glm::vec2 m) { return lh && glm::length(m - lh->at) <= kLengthHandleHit; };
  const bool lengthHot = free && !app.activeDrag && onLength(mouse);
  std::optional<GizmoHandle> hot;
  if (haveGizmo && !app.activeDrag && free && !lengthHot) hot = hitGizmo(app.gizmo, gv, mouse);

  // Left presses in order (two may come within one slow frame: a double-click).
  for (const EditorApp::MousePress& p : app.leftPresses) {
    const glm::vec2 at = p.at - glm::vec2(app.view.x, app.view.y);
    const bool in = at.x >= 0 && at.y >= 0 && at.x < app.view.width && at.y < app.view.height;
    if (!in || !free || p.alt || app.view.drag != DragKind::None || app.activeDrag) continue;
    followPress(app, at, true);  // a press before this one was released by now
    if (onLength(at) && !p.doubleClick) {
      startLengthDrag(app, *lh, at);
      continue;
    }
    pressInView(app, at, haveGizmo ? hitGizmo(app.gizmo, gv, at) : std::nullopt, p);
  }
  followPress(app, mouse, false);
  // The part under the cursor, highlighted (none over a handle, or while something is dragged).
  app.view.hoverInView.reset();
  if (free && !hot && !lengthHot && !app.activeDrag && app.view.drag == DragKind::None)
    app.view.hoverInView = app.picker.pick(render::rayFromPixel(app.view.camera, mouse, gv.width, gv.height));
  if (app.activeDrag && app.activeDrag->onPart) app.view.hoverInView = app.activeDrag->slots[0];

  if (app.activeDrag) {
    runDrag(app, mouse);
  } else {
    if (haveGizmo) drawGizmo(app, app.gizmo, hot);
    if (lh) drawLengthHandle(app, *lh, lengthHot);
  }
  recordPartPoints(app, haveGizmo);
  if (!app.options.layoutFile.empty()) app.layout["view"] = {app.view.x, app.view.y, app.view.width, app.view.height};
  drawBalance(app);
  drawEmptyHint(app);
}

}  // namespace bm::app
