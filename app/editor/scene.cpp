// What the viewport shows: evaluate(library, document), re-run only when the document changed,
// drawn with selection tints; during a plain gizmo drag the last state is drawn moved by the
// drag (no evaluation until release), during a live (Shift) drag connections re-run every frame
// while that fits the frame budget.
#include <algorithm>
#include <chrono>

#include "app/editor/editor_app.h"
#include "app/editor/model/evaluation_status.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/pose_commands.h"
#include "engine/creature/stand.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/limit_surface.h"

namespace bm::app {

glm::vec3 selectionTint(int order) {
  static const glm::vec3 tints[] = {{1.0f, 0.55f, 0.25f}, {0.35f, 0.62f, 1.0f}, {0.45f, 0.85f, 0.4f},
                                    {0.8f, 0.45f, 0.9f}};
  if (order < 0) return glm::vec3(1.0f);
  return tints[order % 4];
}

namespace {
// Samples of the view at rest (a drag draws one): edges as smooth as the pictures'.
constexpr int kViewSamples = 4;
// The part under the cursor is drawn this much lighter (a factor on its tint; the clay then comes
// near white, a selected part's tint brightens), so the artist sees what a click would select.
constexpr float kHoverLighten = 1.22f;
// The ground grid reaches this far past the creature's furthest point from the origin, and at
// least this far (metres): a cat's grid is still a floor, a giraffe's reaches past its nose.
constexpr float kGridPastCreature = 1.25f;
constexpr float kMinGridHalfExtent = 1.0f;

float gridHalfExtent(const Aabb& b) {
  const float reach = std::max({std::abs(b.min.x), std::abs(b.max.x), std::abs(b.min.z), std::abs(b.max.z)});
  return std::max(kMinGridHalfExtent, kGridPastCreature * reach);
}

// A creature still being built is framed with the room of the body it is built on (the corners
// of the whole-body box of the chest's animal, else the first part's), so one chosen chest is not
// a screen-filling close-up and the next parts land in view without the camera jumping.
void addAnimalRoom(const EditorApp& app, std::vector<glm::vec3>& points) {
  const auto& parts = app.model.current.doc.parts;
  if (parts.empty()) return;
  const PartPlacement* body = app.model.current.doc.find(Slot::Chest);
  const Animal* a = app.lib.library.find(body ? body->animal : parts.front().animal);
  if (!a) return;
  Aabb box;
  for (const auto& part : a->parts) box.extend(bounds(part->skin.positions));
  if (box.empty()) return;
  for (int i = 0; i < 8; ++i)
    points.emplace_back((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                        (i & 4) ? box.max.z : box.min.z);
}
}  // namespace

namespace {
// A new evaluated state: it is the rest the pose applies to, with a rig of its own.
void restChanged(EditorApp& app) {
  app.pose.rest = app.shown;
  app.pose.restWelded = app.shownWelded;
  app.pose.rig.reset();
  app.pose.shownValid = false;
  refreshPose(app);
}
}  // namespace

void refreshEvaluation(EditorApp& app) {
  if (!app.model.library) return;
  EditorSnapshot preview;
  const EditorSnapshot* target = &app.model.current;
  if (app.activeDrag && app.activeDrag->length) {
    // A length drag has no rigid preview: the bone rules shape the part, every frame.
    const PartPlacement* p = app.activeDrag->base.doc.find(app.activeDrag->slots[0]);
    preview = proportionedSnapshot(app.activeDrag->base, app.activeDrag->slots[0], app.activeDrag->length->now,
                                   p ? p->thickness : 1.0f, app.model.mirror);
    target = &preview;
  } else if (app.activeDrag) {
    if (!app.activeDrag->live || app.lastEvaluationMs > EditorApp::kFrameBudgetMs) return;
    preview = transformedSnapshot(app.activeDrag->base, *app.model.library, app.activeDrag->slots,
                                  app.activeDrag->delta, app.model.mirror, app.shown.get());
    target = &preview;
  }
  // A pose alone changes no evaluation: the shown state is posed again (refreshPose).
  if (app.shown && target->doc.sameShape(app.shownSnapshot.doc)) {
    app.shownSnapshot.doc.pose = target->doc.pose;
    refreshPose(app);
    return;
  }
  Evaluation e = app.evaluator.evaluate(*app.model.library, target->doc);
  app.lastEvaluationMs = e.milliseconds;
  if (!e.state) {
    std::string msg = "the creature cannot be evaluated:";
    for (const DocumentProblem& p : e.problems) msg += " " + p.field + ": " + p.message + ";";
    app.say(msg, true);
    app.shownSnapshot = *target;  // do not retry every frame
    return;
  }
  // Open joints and rule warnings join what the last command said (only when not dragging).
  if (!app.activeDrag)
    if (const std::string w = evaluationWarning(e); !w.empty()) app.say(app.status + (app.status.empty() ? "" : " | ") + "warning: " + w, true);
  app.evaluation = e;
  app.shown = e.state;
  app.shownIsFinal = false;
  app.advice.reset();
  app.shownWelded = mergeCreature(*e.state);
  app.shownSmooth = QuadMesh{};
  app.shownSmoothLevels = 0;
  app.shownSnapshot = *target;
  app.pickerStale = true;
  restChanged(app);
}

void refreshFinal(EditorApp& app) {
  if (app.activeDrag || app.shownIsFinal || !app.shown || !app.model.library) return;
  Evaluation e = app.finalEvaluator.evaluate(*app.model.library, app.shownSnapshot.doc);
  app.shownIsFinal = true;  // also when it failed: the interactive state stays shown
  if (!e.state) return;
  app.evaluation = e;
  app.shown = e.state;
  app.advice = assessPlausibility(*app.model.library, app.shownSnapshot.doc, *e.state);
  app.shownWelded = mergeCreature(*e.state);
  app.shownSmooth = QuadMesh{};
  app.shownSmoothLevels = 0;
  app.pickerStale = true;
  restChanged(app);
}

const PoseRig* poseRigOf(EditorApp& app) {
  if (!app.pose.rest) return nullptr;
  if (!app.pose.rig) {
    auto rig = std::make_shared<PoseRig>(makePoseRig(*app.pose.rest));
    if (rig->ok() && app.model.library)
      app.pose.plan = bodyPlan(rig->rig, *app.pose.rest, creatureFeet(*app.model.library, app.shownSnapshot.doc));
    app.pose.rig = rig;
  }
  return app.pose.rig.get();
}

void refreshPose(EditorApp& app) {
  if (!app.pose.rest) return;
  const Pose& want = app.pose.drag ? app.pose.drag->preview : app.model.current.doc.pose;
  if (app.pose.shownValid && want == app.pose.shown) return;
  app.pose.shown = want;
  app.pose.shownValid = true;
  std::shared_ptr<const CreatureState> state = app.pose.rest;
  MergedSurface welded = app.pose.restWelded;
  if (!isRestPose(want)) {
    const PoseRig* rig = poseRigOf(app);
    std::string unknown;
    const Pose known = rig && rig->ok() ? knownJointsOf(rig->rig, want, &unknown) : Pose{};
    if (!unknown.empty() && unknown != app.pose.unknownJoint)
      app.say("warning: the pose names joint " + unknown + ", which this creature does not have; it is left out", true);
    app.pose.unknownJoint = unknown;
    if (rig && !rig->ok()) app.say("the creature cannot be posed: " + rig->error, true);
    PosedCreature posed = rig && rig->ok() ? poseCreature(*rig, app.pose.rest, known) : PosedCreature{};
    if (posed.ok() && posed.state) {
      state = posed.state;
      welded = std::move(posed.welded);
    }
  }
  app.shown = state;
  app.shownWelded = std::move(welded);
  app.shownSmooth = QuadMesh{};
  app.shownSmoothLevels = 0;
  app.pickerStale = true;
}

void refreshSmooth(EditorApp& app) {
  const int want = app.activeDrag || app.pose.drag || !app.shownWelded.ok() ? 0 : app.view.smoothLevels;
  if (want == app.shownSmoothLevels) return;
  app.shownSmooth = want > 0 ? limitSurface(app.shownWelded.mesh, want) : QuadMesh{};
  app.shownSmoothLevels = want;
  // A subdivision that was refused comes back as the cage: drawn as the cage.
  if (app.shownSmooth.quads.size() != (std::size_t(1) << (2 * want)) * app.shownWelded.mesh.quads.size()) {
    app.shownSmooth = QuadMesh{};
    app.shownSmoothLevels = want;
  }
}

render::DrawList sceneDrawList(const EditorApp& app) {
  render::DrawList list;
  if (!app.shown) return list;
  const std::optional<Slot> hovered = app.view.hoverInList ? app.view.hoverInList : app.view.hoverInView;
  auto tintOf = [&](Slot s) {
    const glm::vec3 t = selectionTint(selectionIndexOf(app.model, s));
    return hovered == s ? t * kHoverLighten : t;
  };
  // Which parts move with the drag without re-evaluation.
  bool rigidPreview = app.activeDrag && !app.activeDrag->length &&
                      (!app.activeDrag->live || app.lastEvaluationMs > EditorApp::kFrameBudgetMs);
  auto dragged = [&](Slot s) {
    if (!rigidPreview) return false;
    for (Slot d : app.activeDrag->slots)
      if (d == s || (app.model.mirror && mirrorSlot(d) == s)) return true;
    return false;
  };
  // Unless parts move rigidly, the welded skin is drawn, each part's group of quads with its own
  // selection tint: its normals run across the seams, so the creature reads as one surface,
  // selected or not (parts are picked from the state, not from this).
  // The smooth view draws the welded skin's limit surface (quad k's children are 4k..4k+3, so
  // each group's range scales) and its wireframe the cage.
  const bool welded = !rigidPreview && app.shownWelded.ok() && !app.shownWelded.mesh.quads.empty();
  const bool smooth = welded && app.shownSmoothLevels > 0 && !app.shownSmooth.quads.empty();
  const std::uint32_t scale = smooth ? 1u << (2 * app.shownSmoothLevels) : 1u;
  if (welded)
    for (const MergedGroup& g : app.shownWelded.groups) {
      const std::optional<Slot> s = slotFromName(g.name);
      const glm::vec3 tint = s ? tintOf(*s) : glm::vec3(1.0f);
      if (g.quadCount == 0) continue;
      list.skins.push_back({smooth ? &app.shownSmooth : &app.shownWelded.mesh, glm::mat4(1.0f), tint,
                            g.firstQuad * scale, g.quadCount * scale});
      if (smooth) list.cages.push_back({&app.shownWelded.mesh, glm::mat4(1.0f)});
    }
  static const glm::mat4 mirrorX = glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                                             glm::vec4(0, 0, 0, 1));
  for (Slot s : allPartSlots()) {
    const PartState* p = app.shown->part(s);
    if (!p || !app.model.current.doc.find(s)) continue;
    glm::mat4 t(1.0f);
    if (dragged(s)) {
      bool direct = false;
      for (Slot d : app.activeDrag->slots) direct |= d == s;
      t = direct ? app.activeDrag->delta : mirrorX * app.activeDrag->delta * mirrorX;
    }
    const glm::vec3 tint = tintOf(s);
    if (!welded) list.skins.push_back({&p->skin, t, tint});
    for (const BoneState& b : p->bones) list.bones.push_back({&b.mesh, t, glm::vec3(1.0f)});
  }
  return list;
}

void renderScene(EditorApp& app) {
  render::DrawList list = sceneDrawList(app);
  float aspect = float(app.view.viewport.width) / float(app.view.viewport.height);
  if (app.view.frameRequested && !list.skins.empty()) {
    render::DrawList framed;  // the selected parts' own skins (the drawn one may be welded)
    if (app.view.frameSelection && !app.model.selection.empty())
      for (Slot s : allPartSlots())
        if (const PartState* p = app.shown->part(s); p && selectionIndexOf(app.model, s) >= 0)
          framed.skins.push_back({&p->skin});
    std::vector<glm::vec3> points = (framed.skins.empty() ? list : framed).worldPoints();
    if (framed.skins.empty()) addAnimalRoom(app, points);
    // 0.7 of the view: the whole creature with a margin.
    render::framePoints(app.view.camera, points, aspect, 0.7f);
    app.view.frameRequested = false;
    app.view.frameSelection = false;
  }
  if (app.view.options.grid.show && app.shown) {
    // The ground Stand puts the feet on (y = 0), reaching past the creature.
    Aabb b = list.worldBounds();
    app.view.options.grid.height = 0;
    if (!b.empty()) app.view.options.grid.halfExtent = gridHalfExtent(b);
  }
  render::RenderOptions o = app.view.options;
  // The viewport's dark grey, except in silhouette mode: a black shape on paper, as the
  // silhouette render and the sheet an artist draws over (dark grey on dark grey did not read).
  o.background = o.silhouette ? glm::vec4(0.96f, 0.95f, 0.93f, 1.0f) : glm::vec4(0.17f, 0.17f, 0.19f, 1.0f);
  if (o.silhouette) o.silhouetteColour = {0.02f, 0.02f, 0.03f};
  // While something is dragged the view is drawn without the bones hidden in the skin, and while
  // the pointer moves at one sample, so that a frame keeps up with the hand under a software
  // renderer (llvmpipe: 4x multisampling makes the griffin's frame 80 ms instead of 30); once
  // input rests (settledView) the view is drawn multisampled through the view target. A picture
  // of the window is always taken multisampled.
  const render::Viewport vp = app.view.viewport;
  const bool dragging = app.activeDrag || app.view.drag != DragKind::None;
  if (dragging && !o.xray) o.showBones = false;
  const bool picture = !app.windowShot.empty() || (app.quitConfirmed && !app.options.screenshotOnExit.empty());
  if (dragging || (!app.settledView && !picture)) {
    app.renderer->render(list, app.view.camera, vp, o);
    return;
  }
  std::string error;
  if (!app.viewTarget) app.viewTarget = std::make_unique<render::ViewTarget>();
  if (!app.viewTarget->prepare(vp.width, vp.height, kViewSamples, error)) {
    app.renderer->render(list, app.view.camera, vp, o);
    return;
  }
  app.viewTarget->bind();
  app.renderer->render(list, app.view.camera, {0, 0, vp.width, vp.height}, o);
  app.viewTarget->present(vp.x, vp.y);
}

}  // namespace bm::app
