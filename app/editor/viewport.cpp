// The 3D view's input: navigation (navigation.h), picking by Embree ray (clicking any piece
// selects its whole connected group; Shift or Ctrl adds), and our gizmo (model/gizmo.h), drawn
// with the ImGui foreground draw list over the rendered scene.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/editor_app.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/part_commands.h"

namespace bm::app {
namespace {

GizmoView gizmoView(const EditorApp& app) {
  return {app.view.camera, int(app.view.width), int(app.view.height)};
}

// The gizmo sits at the mean pivot of the first selected group; local axes are the clicked
// part's rotation.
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
    if (const PartState* p = app.shown->part(app.model.selection[0])) {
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

// Test hook: for every part a window pixel whose ray hits that part.
void recordPartPoints(EditorApp& app) {
  if (app.options.layoutFile.empty() || !app.shown) return;
  GizmoView v = gizmoView(app);
  for (Slot s : allSlots()) {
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
      if (app.picker.pick(render::rayFromPixel(v.camera, *px, v.width, v.height)) == s) {
        app.recordPoint("part:" + std::string(slotName(s)), *px + glm::vec2(app.view.x, app.view.y));
        break;
      }
    }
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

}  // namespace

void drawViewport(EditorApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  app.view.x = Layout::kPanelWidth;
  app.view.y = Layout::kMenuHeight;
  app.view.width = std::max(1.0f, io.DisplaySize.x - Layout::kPanelWidth);
  app.view.height = std::max(1.0f, io.DisplaySize.y - Layout::kMenuHeight - Layout::kStatusHeight);
  float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  app.view.viewport = {int(app.view.x * sx), int(Layout::kStatusHeight * sy), int(app.view.width * sx),
                       int(app.view.height * sy)};
  if (app.pickerStale && app.shown) {
    app.picker.rebuild(*app.shown, app.view.options.xray);
    app.pickerStale = false;
  }

  glm::vec2 mouse(io.MousePos.x - app.view.x, io.MousePos.y - app.view.y);
  bool inside = mouse.x >= 0 && mouse.y >= 0 && mouse.x < app.view.width && mouse.y < app.view.height;
  bool free = inside && !io.WantCaptureMouse && !app.question && app.pathDialog.empty();
  GizmoView gv = gizmoView(app);

  // Navigation first: it owns Alt (Maya) and the middle button (Blender).
  MouseButtons b{io.MouseDown[0], io.MouseDown[2], io.MouseDown[1]};
  Modifiers mods{io.KeyAlt, io.KeyShift, io.KeyCtrl};
  if (app.view.drag == DragKind::None && free && !app.activeDrag &&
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

  bool haveGizmo = placeGizmo(app);
  std::optional<GizmoHandle> hot;
  if (haveGizmo && !app.activeDrag && free) hot = hitGizmo(app.gizmo, gv, mouse);

  if (app.view.drag == DragKind::None && free && ImGui::IsMouseClicked(0) && !app.activeDrag) {
    if (hot) {
      ActiveDrag d;
      d.drag = {app.gizmo, *hot, mouse};
      d.base = app.model.current;
      Slot first = app.model.selection[0];
      d.live = io.KeyShift && dragTouchesConnections(app.model.current, {first});
      d.slots = d.live ? std::vector<Slot>{first} : groupOf(app.model.current, first);
      app.activeDrag = d;
    } else {
      render::Ray ray = render::rayFromPixel(app.view.camera, mouse, gv.width, gv.height);
      std::optional<Slot> hit = app.picker.pick(ray);
      bool add = io.KeyShift || io.KeyCtrl;
      if (hit) {
        selectPart(app.model, *hit, add);
        auto groups = selectionGroups(app.model);
        std::string msg = "selected";
        for (std::size_t i = 0; i < groups.size(); ++i) {
          msg += i == 0 ? " " : ", then ";
          if (groups[i].size() > 4) {  // a whole body: name the clicked part, count the rest
            msg += std::string(slotName(app.model.selection[i])) + " with " + std::to_string(groups[i].size() - 1) +
                   " connected parts";
            continue;
          }
          for (std::size_t k = 0; k < groups[i].size(); ++k)
            msg += (k ? "+" : "") + std::string(slotName(groups[i][k]));
        }
        if (groups.size() == 1) msg += ". Shift-click another part to connect to it, or drag the gizmo";
        app.say(groups.empty() ? "selection cleared" : msg);
      } else if (!add) {
        clearSelection(app.model);
      }
    }
  }

  if (app.activeDrag) {
    ActiveDrag& d = *app.activeDrag;
    d.delta = gizmoDelta(d.drag, gv, mouse, io.KeyCtrl);
    Gizmo moved = d.drag.gizmo;
    moved.centre = glm::vec3(d.delta * glm::vec4(moved.centre, 1.0f));
    drawGizmo(app, moved, d.drag.handle);
    float amount = gizmoAmount(d.drag, gv, mouse, io.KeyCtrl);
    const char* unit = d.drag.gizmo.mode == GizmoMode::Translate ? " m" : d.drag.gizmo.mode == GizmoMode::Rotate ? " deg" : "x";
    char buf[160];
    const char* doing = d.drag.gizmo.mode == GizmoMode::Translate ? "moving:" : d.drag.gizmo.mode == GizmoMode::Rotate ? "rotating:" : "scaling:";
    std::snprintf(buf, sizeof buf, "%s %.3f%s%s", d.live ? "live re-connection:" : doing, amount, unit,
                  d.live ? (app.lastEvaluationMs <= EditorApp::kFrameBudgetMs ? " (re-evaluated every frame)"
                                                                               : " (re-evaluated on release)")
                         : "");
    app.say(buf);
    if (!io.MouseDown[0]) {
      const char* what = d.drag.gizmo.mode == GizmoMode::Translate ? "move" : d.drag.gizmo.mode == GizmoMode::Rotate ? "rotate" : "scale";
      EditorSnapshot next = transformedSnapshot(d.base, *app.model.library, d.slots, d.delta, app.model.mirror, app.shown.get());
      std::string label = std::string(what) + " " + std::string(slotName(d.slots[0])) + (d.slots.size() > 1 ? " group" : "");
      app.activeDrag.reset();
      if (commit(app.model, std::move(next), label)) app.say(label);
    }
  } else if (haveGizmo) {
    drawGizmo(app, app.gizmo, hot);
  }
  recordPartPoints(app);
  drawEmptyHint(app);
}

}  // namespace bm::app
