#include "app/editor/import_window.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "app/cli/commands.h"
#include "app/editor/editor_app.h"
#include "app/editor/model/display_names.h"
#include "app/editor/model/file_paths.h"

namespace bm::app {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPopup = "Import animal";
// The window fills the editor but for this margin (pixels), and its preview this share of its width.
constexpr float kWindowMargin = 40;
constexpr float kPreviewShare = 0.46f;
// The preview drawn with 4 samples, as the settled view.
constexpr int kPreviewSamples = 4;
// Degrees of orbit per pixel dragged on the preview; each wheel step dollies by this factor.
constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kWheelDolly = 0.9f;
// Loops: the pixels of a cut's line in front of the model, and behind it (drawn dimmer).
constexpr float kLoopFront = 3.0f, kLoopBack = 1.5f;

// A colour per region (left and right alike: the right parts are the left's mirror), bright
// enough for a loop and mixed with the clay for a part.
glm::vec3 regionColour(Region r) {
  static const glm::vec3 kColours[] = {
      {0.95f, 0.80f, 0.25f}, {0.95f, 0.55f, 0.20f}, {0.80f, 0.62f, 0.45f}, {0.65f, 0.50f, 0.80f},
      {0.85f, 0.35f, 0.55f}, {0.30f, 0.65f, 0.95f}, {0.30f, 0.85f, 0.75f}, {0.45f, 0.90f, 0.35f},
      {0.95f, 0.40f, 0.35f}, {0.80f, 0.75f, 0.30f}, {0.40f, 0.45f, 0.95f},
  };
  return kColours[static_cast<int>(r)];
}
ImU32 imColour(glm::vec3 c, float alpha = 1) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

// The result's cut surface with its quads grouped by slot, so each slot draws in its colour.
void rebuildSurface(ImportWindow& w, const import::ImportResult& r) {
  w.surfaceOf = &r;
  const import::CutPreview& p = r.preview;
  const std::uint64_t version = w.surface.version + 1;
  w.surface = QuadMesh{};
  w.surface.version = version;
  w.slotQuads.clear();
  w.surface.positions = p.surface.positions;
  if (p.quadSlot.size() != p.surface.quads.size()) {  // not cut: one grey surface
    w.surface.quads = p.surface.quads;
    return;
  }
  for (Slot s : allSlots()) {
    const auto first = static_cast<std::uint32_t>(w.surface.quads.size());
    for (std::size_t q = 0; q < p.quadSlot.size(); ++q)
      if (p.quadSlot[q] == s) w.surface.quads.push_back(p.surface.quads[q]);
    const auto count = static_cast<std::uint32_t>(w.surface.quads.size()) - first;
    if (count) w.slotQuads.push_back({s, {first, count}});
  }
}

std::optional<glm::vec2> toImage(const ImportWindow& w, const glm::vec3& p) {
  const glm::vec4 c = w.camera.projectionMatrix(w.width / w.height) * w.camera.viewMatrix() * glm::vec4(p, 1);
  if (c.w <= 0) return std::nullopt;
  const glm::vec2 ndc(c.x / c.w, c.y / c.w);
  return glm::vec2(w.x + (ndc.x * 0.5f + 0.5f) * w.width, w.y + (0.5f - ndc.y * 0.5f) * w.height);
}

// Each cut as a loop over the image; a segment on the far side of its loop (facing away from the
// eye, judged from the loop's centre) thinner and dimmer.
void drawLoops(EditorApp& app, const ImportWindow& w, const import::CutPreview& p) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(w.x, w.y), ImVec2(w.x + w.width, w.y + w.height), true);
  const glm::vec3 eye = w.camera.eye();
  for (const import::CutLoop& c : p.cuts) {
    if (c.loop.size() < 2) continue;
    glm::vec3 centre(0);
    for (const glm::vec3& v : c.loop) centre += v;
    centre /= static_cast<float>(c.loop.size());
    const glm::vec3 colour = c.problem.empty() ? regionColour(slotRegion(c.slot)) : glm::vec3(1.0f, 0.2f, 0.2f);
    for (std::size_t i = 0; i < c.loop.size(); ++i) {
      const glm::vec3 a = c.loop[i], b = c.loop[(i + 1) % c.loop.size()], mid = 0.5f * (a + b);
      const auto pa = toImage(w, a), pb = toImage(w, b);
      if (!pa || !pb) continue;
      const bool front = glm::dot(mid - centre, eye - mid) > 0;
      dl->AddLine(ImVec2(pa->x, pa->y), ImVec2(pb->x, pb->y), imColour(colour, front ? 1.0f : 0.45f),
                  front ? kLoopFront : kLoopBack);
    }
    if (const auto at = toImage(w, centre)) app.recordPoint("import:loop:" + std::string(slotName(c.slot)), *at);
  }
  dl->PopClipRect();
}

// The preview image: orbit by dragging on it, dolly with the wheel, and the named views below.
void drawPreview(EditorApp& app, ImportWindow& w, const import::ImportResult* r, ImVec2 size) {
  w.x = ImGui::GetCursorScreenPos().x;
  w.y = ImGui::GetCursorScreenPos().y;
  w.width = size.x;
  w.height = size.y;
  if (r && w.surfaceOf != r) rebuildSurface(w, *r);
  // Last frame's picture: renderImportPreview draws this frame's into the same texture.
  const unsigned tex = w.target.width() == int(size.x) && w.target.height() == int(size.y) ? w.texture : 0;
  if (tex) ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(tex)), size, ImVec2(0, 1), ImVec2(1, 0));
  else ImGui::Dummy(size);
  ImGui::SetItemAllowOverlap();
  app.recordItem("import:preview");
  if (ImGui::IsItemHovered()) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) {
      w.camera.yawDegrees -= io.MouseDelta.x * kOrbitDegreesPerPixel;
      w.camera.pitchDegrees = std::clamp(w.camera.pitchDegrees + io.MouseDelta.y * kOrbitDegreesPerPixel, -89.0f, 89.0f);
    }
    if (io.MouseWheel != 0) w.camera.distance *= std::pow(kWheelDolly, io.MouseWheel);
  }
  if (r) drawLoops(app, w, r->preview);
  auto view = [&](const char* label, render::NamedView v) {
    if (ImGui::Button(label)) {
      const render::OrbitCamera named = render::namedViewCamera(v);
      w.camera.yawDegrees = named.yawDegrees;
      w.camera.pitchDegrees = named.pitchDegrees;
      w.frameRequested = true;
    }
    ImGui::SameLine();
  };
  view("Side", render::NamedView::Side);
  view("Front", render::NamedView::Front);
  view("Top", render::NamedView::Top);
  view("Three-quarter", render::NamedView::ThreeQuarter);
  ImGui::TextDisabled("drag to turn, wheel to zoom");
}

// The id and name fields, and what is wrong with the id (or where the animal will be written).
bool drawIdFields(EditorApp& app, ImportWindow& w, std::string& idProblem) {
  ImportSession& s = *w.session;
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Id");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(220);
  if (ImGui::InputText("##id", w.id, sizeof w.id)) {
    s.id = w.id;
    s.changed();
    w.writeError.clear();
  }
  app.recordItem("import:id");
  ImGui::SameLine();
  ImGui::TextUnformatted("Name");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(260);
  if (ImGui::InputTextWithHint("##name", s.id.c_str(), w.name, sizeof w.name)) {
    s.name = w.name;
    s.changed();
  }
  app.recordItem("import:name");
  const fs::path lib = userLibraryDir();
  idProblem = lib.empty() ? "no user library (HOME is not set)" : newAnimalIdProblem(s.id, app.lib.library, lib, app.baseLibraryDirs);
  if (!idProblem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "Id: %s", idProblem.c_str());
  else ImGui::TextDisabled("Writes %s", displayPath(lib / s.id).c_str());
  app.recordItem("import:idsays");
  app.recordPoint(idProblem.empty() ? "import:idok" : "import:idbad", glm::vec2(0));
  return idProblem.empty();
}

// A slider per cut (centre and left: the right parts are the left's mirror) with a step button
// each way; its problem, if any, under it.
void drawCuts(EditorApp& app, ImportWindow& w, const import::ImportResult& r) {
  ImportSession& s = *w.session;
  ImGui::TextUnformatted("Cuts: edge loops from the one nearest the joint (+ towards the part's end)");
  for (const import::CutLoop& c : r.preview.cuts) {
    if (slotSide(c.slot) == Side::Right) continue;
    const std::string key(slotName(c.slot));
    ImGui::PushID(key.c_str());
    const glm::vec3 colour = regionColour(slotRegion(c.slot));
    ImGui::ColorButton("##colour", ImVec4(colour.r, colour.g, colour.b, 1), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    int shift = s.cutShift(c.slot);
    const int lo = std::min(c.fewest, shift), hi = std::max(c.most, shift);
    if (ImGui::ArrowButton("##less", ImGuiDir_Left)) s.setCutShift(c.slot, std::max(lo, shift - 1));
    app.recordItem("import:cut-:" + key);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(180);
    if (ImGui::SliderInt("##shift", &shift, lo, hi, "%+d")) s.setCutShift(c.slot, shift);
    app.recordItem("import:cut:" + key);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##more", ImGuiDir_Right)) s.setCutShift(c.slot, std::min(hi, shift + 1));
    app.recordItem("import:cut+:" + key);
    app.recordPoint("import:cutat:" + key + ":" + std::to_string(c.shift), glm::vec2(0));  // what the shown run used
    ImGui::SameLine();
    const std::string label = slotDisplayName(*proximalSlot(c.slot)) + " | " + slotDisplayName(c.slot);
    ImGui::TextUnformatted(label.c_str());
    if (!c.problem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "  %s", c.problem.c_str());
    ImGui::PopID();
  }
}

// A combo giving a joint its slot.
void jointCombo(EditorApp& app, ImportSession& s, const std::string& joint, std::optional<Slot> now) {
  ImGui::PushID(joint.c_str());
  ImGui::SetNextItemWidth(170);
  const std::string preview = now ? slotDisplayName(*now) : std::string("(unmapped)");
  if (ImGui::BeginCombo("##slot", preview.c_str())) {
    for (Slot slot : allSlots()) {
      if (ImGui::Selectable(slotDisplayName(slot).c_str(), now == slot) && now != slot) s.setJointSlot(joint, slot);
      app.recordItem("import:jointslot:" + joint + ":" + std::string(slotName(slot)));
    }
    ImGui::EndCombo();
  }
  app.recordItem("import:joint:" + joint);
  ImGui::SameLine();
  ImGui::TextUnformatted(joint.c_str());
  ImGui::PopID();
}

// The joints by slot (the unmapped ones first, open), each with its combo.
void drawJoints(EditorApp& app, ImportSession& s, const import::ImportResult& r) {
  const import::SkinnedModel* m = s.model();
  if (!m || r.mapping.slotOf.size() != m->joints.size()) return;
  // Where the shown run put each joint the artist gave a slot (for tests: the run used it).
  for (const auto& [joint, slot] : s.jointOverrides())
    for (std::size_t j = 0; j < m->joints.size(); ++j)
      if (m->joints[j].name == joint && r.mapping.slotOf[j])
        app.recordPoint("import:override:" + joint + ":" + std::string(slotName(*r.mapping.slotOf[j])), glm::vec2(0));
  std::vector<std::size_t> unmapped;
  for (std::size_t j = 0; j < m->joints.size(); ++j)
    if (!r.mapping.slotOf[j]) unmapped.push_back(j);
  if (!unmapped.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "Unmapped joints (%zu): give each a slot", unmapped.size());
    for (std::size_t j : unmapped) jointCombo(app, s, m->joints[j].name, std::nullopt);
  }
  for (Slot slot : allSlots()) {
    std::vector<std::size_t> in;
    for (std::size_t j = 0; j < m->joints.size(); ++j)
      if (r.mapping.slotOf[j] == slot) in.push_back(j);
    const std::string head = slotDisplayName(slot) + " (" + std::to_string(in.size()) + " joint" +
                             (in.size() == 1 ? "" : "s") + ")###joints" + std::string(slotName(slot));
    ImGui::PushStyleColor(ImGuiCol_Text, in.empty() && slot != Slot::Tail ? ImVec4(1.0f, 0.45f, 0.4f, 1)
                                                                         : ImGui::GetStyleColorVec4(ImGuiCol_Text));
    const bool open = ImGui::TreeNode(head.c_str());
    ImGui::PopStyleColor();
    app.recordItem("import:slot:" + std::string(slotName(slot)));
    if (!open) continue;
    for (std::size_t j : in) jointCombo(app, s, m->joints[j].name, slot);
    ImGui::TreePop();
  }
}

// The run's problems (red) and notes (grey); while it runs, its progress.
void drawOutcome(ImportSession& s, const import::ImportResult* r) {
  if (!s.readError().empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%s", s.readError().c_str());
  if (!r) return;
  if (!r->problems.empty())
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "Cannot be imported as it is (nothing is written):");
  for (const std::string& p : r->problems) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.55f, 0.5f, 1));
    ImGui::TextWrapped("- %s", p.c_str());
    ImGui::PopStyleColor();
  }
  for (const std::string& n : r->notes) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("- %s", n.c_str());
    ImGui::PopStyleColor();
  }
}

// The library's folders to scan again: the editor's own, the user library (written into), and the
// folders of animals a document brought in.
std::vector<fs::path> rescanDirs(const EditorApp& app, const fs::path& userLib) {
  std::vector<fs::path> dirs = app.baseLibraryDirs;
  auto has = [&](const fs::path& d) { return std::find(dirs.begin(), dirs.end(), d) != dirs.end(); };
  if (!has(userLib)) dirs.push_back(userLib);
  for (const auto& [id, dir] : app.lib.dirs)
    if (!has(dir.parent_path()) && !has(dir)) dirs.push_back(dir);
  return dirs;
}

// The library scanned again after a write: every state evaluated against the old one goes.
void replaceLibrary(EditorApp& app, io::LoadedLibrary lib) {
  app.lib = std::move(lib);
  app.model.library = &app.lib.library;
  app.evaluator.clear();
  app.finalEvaluator.clear();
  app.shown.reset();
  app.evaluation = Evaluation{};
  app.pose.rest.reset();
  app.pose.rig.reset();
  app.pose.shownValid = false;
  app.picker.clear();  // its geometry was the old state's
  app.pickerStale = true;
  buildSilhouette(app);
}

void finishWrite(EditorApp& app, ImportSession::Written written) {
  if (!written.error.empty()) {
    app.importWindow->writeError = written.error;
    app.say("Import: " + written.error, true);
    return;
  }
  const std::string id = app.importWindow->session->id;
  replaceLibrary(app, std::move(written.library));
  const Animal* a = app.lib.library.find(id);
  app.say("imported " + (a ? a->info.name : id) + " into " + displayPath(written.dir) +
              ": it is in the part selectors and From a whole animal",
          !a);
  app.importWindow.reset();
}

// Write and Cancel; true when Cancel closes the window.
bool drawButtons(EditorApp& app, ImportWindow& w, bool idOk) {
  ImportSession& s = *w.session;
  const bool ready = idOk && s.resultIsCurrent() && s.result()->animal && !s.written();
  if (!w.writeError.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%s", w.writeError.c_str());
  if (s.busy()) {
    ImGui::ProgressBar(s.progress(), ImVec2(200, 0), s.writing() ? "writing..." : s.result() ? "importing..." : "reading...");
    ImGui::SameLine();
  }
  ImGui::BeginDisabled(!ready);
  if (ImGui::Button("Write animal", ImVec2(150, 0)) && ready) {
    w.writeError.clear();
    s.write(userLibraryDir(), rescanDirs(app, userLibraryDir()));
  }
  ImGui::EndDisabled();
  app.recordItem("import:write");
  ImGui::SameLine();
  ImGui::BeginDisabled(s.writing());  // the files are being written: they will be there
  const bool cancel = ImGui::Button("Cancel", ImVec2(120, 0)) && !s.writing();
  ImGui::EndDisabled();
  if (cancel) app.say("Import: cancelled, nothing written");
  app.recordItem("import:cancel");
  if (s.busy()) app.recordPoint("import:busy", glm::vec2(0));
  else if (!s.readError().empty() || (s.resultIsCurrent() && !s.result()->animal)) app.recordPoint("import:failed", glm::vec2(0));
  else if (s.resultIsCurrent()) app.recordPoint("import:ready", glm::vec2(0));
  return cancel;
}

// The right column: fields, cuts, joints, the outcome.
void drawSettings(EditorApp& app, ImportWindow& w, const import::ImportResult* r, bool& idOk) {
  std::string idProblem;
  idOk = drawIdFields(app, w, idProblem);
  ImGui::Separator();
  drawOutcome(*w.session, r);
  if (!r) return;
  ImGui::Separator();
  if (!r->preview.cuts.empty()) drawCuts(app, w, *r);
  ImGui::Separator();
  ImGui::TextUnformatted("Joints by slot (a combo gives a joint another slot)");
  drawJoints(app, *w.session, *r);
}

}  // namespace

void startImport(EditorApp& app, const fs::path& model) {
  app.importWindow = std::make_unique<ImportWindow>();
  app.importWindow->session = std::make_unique<ImportSession>(model, [] { glfwPostEmptyEvent(); });
  std::snprintf(app.importWindow->id, sizeof app.importWindow->id, "%s", app.importWindow->session->id.c_str());
  app.say("Import: reading " + displayPath(model));
}

bool importBusy(const EditorApp& app) { return app.importWindow && app.importWindow->session->busy(); }

bool pollImport(EditorApp& app) {
  if (!app.importWindow) return false;
  ImportSession& s = *app.importWindow->session;
  const bool news = s.poll();
  if (news && !s.busy() && !s.written()) {
    const std::string file = s.modelFile().filename().string();
    if (!s.readError().empty()) app.say("Import: " + s.readError(), true);
    else if (s.result() && s.result()->animal)
      app.say("Import: " + file + " cut into " + std::to_string(s.result()->animal->parts.size()) +
              " parts: move a cut or give a joint another slot, then Write animal");
    else if (s.result()) app.say("Import: " + file + " cannot be imported as it is (the window says why)", true);
  }
  if (s.written()) {
    ImportSession::Written w = std::move(*s.written());
    s.written().reset();
    finishWrite(app, std::move(w));
  }
  return news;
}

void drawImportWindow(EditorApp& app) {
  if (app.question) return;  // a question (quit with unsaved work) goes over it; it comes back after
  if (!app.importWindow) {
    // Closed between frames (the animal written): its popup closes too.
    if (ImGui::IsPopupOpen(kPopup) && ImGui::BeginPopupModal(kPopup)) {
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    return;
  }
  ImportWindow& w = *app.importWindow;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::OpenPopup(kPopup);
  ImGui::SetNextWindowPos(ImVec2(kWindowMargin * 0.5f, kWindowMargin * 0.5f));
  ImGui::SetNextWindowSize(ImVec2(display.x - kWindowMargin, display.y - kWindowMargin));
  if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) return;
  const auto& result = w.session->result();
  const import::ImportResult* r = result ? &*result : nullptr;
  ImGui::Text("Model: %s", displayPath(w.session->modelFile()).c_str());
  const float previewW = std::floor(ImGui::GetContentRegionAvail().x * kPreviewShare);
  const float previewH = std::floor(ImGui::GetContentRegionAvail().y - 3 * ImGui::GetFrameHeightWithSpacing());
  ImGui::BeginGroup();
  drawPreview(app, w, r, ImVec2(previewW, std::max(previewH, 64.0f)));
  ImGui::EndGroup();
  ImGui::SameLine();
  bool idOk = false;
  ImGui::BeginChild("##importsettings", ImVec2(0, std::max(previewH, 64.0f)), false);
  drawSettings(app, w, r, idOk);
  ImGui::EndChild();
  const bool close = drawButtons(app, w, idOk);
  if (close) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (close) app.importWindow.reset();
}

void renderImportPreview(EditorApp& app) {
  if (!app.importWindow || app.importWindow->width < 1) return;
  ImportWindow& w = *app.importWindow;
  const int pw = int(w.width), ph = int(w.height);
  std::string error;
  if (!w.target.prepare(pw, ph, kPreviewSamples, error)) return;
  render::DrawList list;
  const glm::vec3 clay(1.0f);
  if (w.slotQuads.empty() && !w.surface.quads.empty()) list.skins.push_back({&w.surface, glm::mat4(1.0f), clay});
  for (const auto& [slot, range] : w.slotQuads)
    list.skins.push_back({&w.surface, glm::mat4(1.0f), 0.35f * clay + 0.75f * regionColour(slotRegion(slot)), range.first,
                          range.second});
  if (w.frameRequested && !w.surface.positions.empty()) {
    render::framePoints(w.camera, w.surface.positions, w.width / w.height, 0.85f);
    w.frameRequested = false;
  }
  const ImportWindow::Drawn now{w.surface.version, pw, ph, w.camera.yawDegrees, w.camera.pitchDegrees,
                                w.camera.distance, w.camera.target};
  if (w.texture && now == w.drawn) return;
  w.drawn = now;
  render::RenderOptions o;
  o.background = glm::vec4(0.13f, 0.13f, 0.15f, 1.0f);
  o.wireframe = true;
  o.wireColour = glm::vec3(0.12f, 0.12f, 0.14f);
  w.target.bind();
  app.renderer->render(list, w.camera, render::Viewport{0, 0, pw, ph}, o);
  w.texture = w.target.resolveTexture();
}

}  // namespace bm::app
