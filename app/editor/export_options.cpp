// The Export dialog's options for OBJ, glb, STL and the rigged glb (issue 15, issue 12 item 4): what `beastmaster
// assemble` offers on the command line (io/export_options.h), as radio buttons and checkboxes
// (each recorded in the layout file, so the gui test can click them). Kept per format for the
// session: the STL starts at its default frame, Z up in millimetres.
#include <imgui.h>

#include <string>

#include "app/editor/editor_app.h"
#include "engine/skin/limit_surface.h"

namespace bm::app {
namespace {

constexpr float kLabelColumn = 110;  // pixels: where the choices start after their label

void label(const char* text) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(text);
  ImGui::SameLine(kLabelColumn);
}

// Radio buttons for `value` among `count` choices, recorded as "export:<key>:<i>".
void choices(EditorApp& app, const char* key, const char* const* names, int count, int& value) {
  for (int i = 0; i < count; ++i) {
    if (i) ImGui::SameLine();
    ImGui::RadioButton(names[i], &value, i);
    app.recordItem(std::string("export:") + key + ":" + std::to_string(i));
  }
}

}  // namespace

io::MeshExportOptions& exportOptionsFor(EditorApp& app, const std::string& kind) {
  if (kind == "export-stl") return app.exportDialog.stl;
  if (kind == "export-glb") return app.exportDialog.glb;
  if (kind == "export-rig") return app.exportDialog.rig;
  return app.exportDialog.obj;
}

void drawExportOptions(EditorApp& app, const std::string& kind) {
  io::MeshExportOptions& o = exportOptionsFor(app, kind);
  const bool obj = kind == "export-obj", glb = kind == "export-glb", stl = kind == "export-stl", rig = kind == "export-rig";
  if (!obj && !glb && !stl && !rig) return;
  ImGui::Separator();
  label("Mesh");
  static const char* const kMesh[] = {"Cage", "Smooth 1", "Smooth 2", "Smooth 3"};
  choices(app, "smooth", kMesh, kMaxSmoothLevels + 1, o.smoothLevels);
  const std::size_t cage = app.shownWelded.mesh.quads.size();
  if (cage > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%zu quads)", cage << (2 * o.smoothLevels));
  }
  if (obj || stl) {
    const io::ExportFrame frame = io::frameOf(o, stl ? io::MeshFormat::Stl : io::MeshFormat::Obj);
    int up = frame.up == io::UpAxis::Z ? 1 : 0;
    int unit = frame.unit == io::Unit::Millimetre ? 2 : frame.unit == io::Unit::Centimetre ? 1 : 0;
    label("Up axis");
    static const char* const kUp[] = {"Y up", "Z up (faces -Y)"};
    choices(app, "up", kUp, 2, up);
    label("Units");
    static const char* const kUnits[] = {"metres", "centimetres", "millimetres"};
    choices(app, "units", kUnits, 3, unit);
    o.up = up ? io::UpAxis::Z : io::UpAxis::Y;
    o.unit = unit == 2 ? io::Unit::Millimetre : unit == 1 ? io::Unit::Centimetre : io::Unit::Metre;
  }
  if (glb) {
    label("Layout");
    ImGui::Checkbox("One merged mesh (a primitive per part)", &o.merged);
    app.recordItem("export:merged");
    ImGui::SameLine();
    ImGui::TextDisabled("glTF: +Y up, metres, normals");
  }
  if (rig) {
    label("Joint names");
    int names = o.rig.naming == RigNaming::Rigify ? 1 : 0;
    static const char* const kNames[] = {"Slot_Bone (any tool)", "Rigify (spine, thigh.L, ...)"};
    choices(app, "rignames", kNames, 2, names);
    o.rig.naming = names ? RigNaming::Rigify : RigNaming::Default;
  }
  if (obj || glb || rig) {
    label("Include");
    ImGui::Checkbox("UVs", &o.uvs);
    app.recordItem("export:uvs");
  }
  if (rig) {
    ImGui::SameLine();
    ImGui::Checkbox("Bone meshes under their joints", &o.rig.boneMeshes);
    app.recordItem("export:rigbones");
  }
  if (obj) {
    ImGui::SameLine();
    ImGui::Checkbox("Normals", &o.normals);
    app.recordItem("export:normals");
    ImGui::SameLine();
    ImGui::Checkbox("Materials (.mtl)", &o.mtl);
    app.recordItem("export:mtl");
  }
  if (!app.model.current.doc.pose.empty()) {
    label("Pose");
    ImGui::Checkbox(rig ? "Posed (the joints turned; the skin stays the bind pose)" : "Posed (off: at rest)", &o.posed);
    app.recordItem("export:posed");
  }
}

}  // namespace bm::app
