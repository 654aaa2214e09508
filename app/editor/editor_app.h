// The editor's one explicit context: everything a panel may read or change, passed by reference
// to each panel's draw function (one file per panel). The headless part (model/) holds the
// document, history and selection; this adds the window, the GL objects and the view.
#pragma once

#define GLFW_INCLUDE_NONE
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/editor/model/document_files.h"
#include "app/editor/model/editor_model.h"
#include "app/editor/model/file_paths.h"
#include "app/editor/model/gizmo.h"
#include "app/editor/model/picking.h"
#include "app/cli/creature_scene.h"
#include "app/editor/import_window.h"
#include "app/editor/navigation.h"
#include "app/platform/file_dialog.h"
#include "engine/advice/plausibility.h"
#include "engine/creature/evaluate.h"
#include "engine/rig/pose.h"
#include "engine/rig/pose_presets.h"
#include "engine/skin/merge.h"
#include "io/export_options.h"
#include "io/library.h"
#include "io/settings_io.h"
#include "render/scene_renderer.h"
#include "render/view_target.h"

namespace bm::app {

// Fixed layout (pixels, window coordinates) so that xdotool tests can find every widget.
struct Layout {
  static constexpr float kMenuHeight = 20;
  static constexpr float kStatusHeight = 26;
  static constexpr float kPanelWidth = 640;
  // The outliner on the right: wide enough for "Right manus (hand): Golden eagle".
  static constexpr float kOutlinerWidth = 264;
};

struct EditorOptions {
  std::filesystem::path openFile;            // `beastmaster FILE`
  std::filesystem::path screenshotOnExit;    // --screenshot-on-exit PNG: the window's last frame
  std::filesystem::path layoutFile;          // BM_EDITOR_LAYOUT: widget rectangles for tests
  bool reportFrameTimes = false;             // --frame-times: mean frame time on exit (stdout)
};

// A gizmo drag in progress: the snapshot it started from and what it moves.
struct ActiveDrag {
  GizmoDrag drag;
  EditorSnapshot base;
  std::vector<Slot> slots;  // parts moved
  bool live = false;        // connections join moved and unmoved parts: they re-run
  bool onPart = false;      // Shift-drag on the part itself (no gizmo handle): in the view plane
  glm::mat4 delta{1.0f};
  // The length handle (issue 13 item 2): the part's length factor when the drag began, the one it
  // has now, and its axis on screen then (view pixels). Every frame previews the evaluation.
  struct Length {
    float from = 1, now = 1;
    glm::vec2 axisStart{0}, axisEnd{0};
  };
  std::optional<Length> length;
};

// A left press on a part with Shift or Ctrl held, not yet a click or a drag: released where it
// was, it adds the part to the selection (or removes it); Shift and moved past kDragPixels, it
// drags that part live (ActiveDrag::onPart).
struct PendingPress {
  glm::vec2 at{0};
  Slot part = Slot::Chest;
  glm::vec3 point{0};  // where the ray met the part: the drag plane goes through it
  bool shift = false;
};

struct ViewState {
  render::OrbitCamera camera = render::namedViewCamera(render::NamedView::ThreeQuarter);
  render::RenderOptions options;
  NavigationStyle navigation = NavigationStyle::Maya;
  DragKind drag = DragKind::None;
  glm::vec2 lastMouse{0};
  bool frameRequested = true;
  bool frameSelection = false;
  // Re-frame as parts are chosen until the artist moves the camera (then the view is theirs).
  bool autoFrame = true;
  render::Viewport viewport;  // GL coordinates of the 3D view
  float x = 0, y = 0, width = 1, height = 1;  // the same in window coordinates (y down)
  std::optional<PendingPress> press;
  // The part under the cursor, in the view or in the outliner's list: drawn highlighted.
  std::optional<Slot> hoverInView, hoverInList;
  bool showOutliner = true;  // View > Outliner
  bool showBalance = false;  // View > Balance: the centre of mass over the support polygon
  // Catmull-Clark levels of the smooth view (engine/skin/limit_surface.h), 0: the cage. One keeps
  // a settled edit under a frame or two (a level costs ~11 ms on the dog's welded skin, the next
  // 65 ms); while parts are dragged the cage is drawn.
  int smoothLevels = 1;
};

// Pose mode (pose_mode.cpp; README, "Pose mode"): joints selected and turned by the rotate gizmo,
// the document's pose applied to the evaluated (rest) state for the view.
struct PoseMode {
  bool on = false;     // Pose > Pose mode (P)
  bool chain = false;  // a turn spreads along the selected joint's chain (model/pose_commands.h)
  std::string joint;   // the selected joint's name (empty: none); kept while the rig is re-made
  std::shared_ptr<const CreatureState> rest;  // the evaluated state the pose is applied to
  MergedSurface restWelded;                   // its welded skin
  std::shared_ptr<const PoseRig> rig;         // of `rest`, made when first needed
  BodyPlan plan;                              // what the one-click poses may move
  Pose shown;                                 // the pose `EditorApp::shown` is in
  bool shownValid = false;
  std::string unknownJoint;  // the first joint the pose names that the creature lacks (said once)
  struct Drag {
    GizmoDrag drag;
    int joint = -1;
    Pose base, preview;
  };
  std::optional<Drag> drag;
};

// A modal question waiting for an answer.
struct PendingQuestion {
  std::string title, text;
  std::vector<std::pair<std::string, std::function<void()>>> answers;
  // The answers Enter and Esc give (-1: none). Enter is always the safe one: it never writes
  // over a file and never throws work away.
  int enterAnswer = -1, escapeAnswer = -1;
};

struct EditorApp {
  EditorOptions options;
  GLFWwindow* window = nullptr;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::ViewTarget> viewTarget;  // the view, multisampled (scene.cpp)
  bool settledView = true;  // input has rested a moment: draw the view multisampled (editor_app.cpp)

  std::vector<std::filesystem::path> baseLibraryDirs;
  io::LoadedLibrary lib;
  EditorModel model;
  DocumentFile file;
  Autosave autosave;
  io::EditorSettings settings;
  std::filesystem::path settingsFile;

  Evaluator evaluator;       // the interactive skin stage: every edit and live drag
  Evaluator finalEvaluator;  // the full skin stage, as exports evaluate: once an edit settles
  bool shownIsFinal = false; // `shown` came from finalEvaluator: it is the surface exports write
  std::optional<Plausibility> advice;  // of the settled (final) state; none while an edit runs
  Evaluation evaluation;
  std::uint64_t evaluatedRevision = ~0ull;
  std::shared_ptr<const CreatureState> shown;  // last good state
  QuadMesh shownSmooth;       // shownWelded's limit surface at shownSmoothLevels (empty: none)
  int shownSmoothLevels = 0;
  MergedSurface shownWelded;                   // its skin welded at the seams (drawn, a tint per part group, unless parts move rigidly)
  EditorSnapshot shownSnapshot;                // the snapshot `shown` came from
  double lastEvaluationMs = 0;
  PartPicker picker;
  bool pickerStale = true;

  ViewState view;
  PoseMode pose;
  Gizmo gizmo;
  std::optional<ActiveDrag> activeDrag;
  static constexpr double kFrameBudgetMs = 12;  // live re-connection runs every frame below this

  // Silhouette for the part selectors (the first animal drawn flat), and where each slot lands.
  unsigned silhouetteTexture = 0;
  int silhouetteWidth = 0, silhouetteHeight = 0;
  std::map<Slot, glm::vec2> silhouetteAnchor;  // pixel in the silhouette image

  // With both a back pair and a front trunk, the parts panel lists one group's selectors at a
  // time (part_selectors_panel.cpp): this one; the group last chosen or selected in the view.
  bool extrasShowFrontTrunk = true;
  std::optional<Slot> extrasSeenSelection;  // the selected part that last chose it

  // The numeric transform panel's values while a field is being dragged (committed on release).
  struct NumericEdit {
    std::optional<Slot> slot;
    glm::vec3 translate{0}, rotate{0};
    float scale = 1;
    float length = 1, thickness = 1;  // the part's proportions (docs/formats.md, "Length and thickness")
  } numeric;
  // Export > Screenshot's options (screenshot.cpp): the command line's picture options.
  struct ScreenshotDialog {
    int width = 1600, height = 1200;
    bool fit = true;  // the longer of width and height kept, the other fitted to the creature
    int view = 0;     // 0 the viewport's direction, 1 side, 2 front, 3 back, 4 top, 5 three-quarter, 6 custom
    float yaw = -40, pitch = 15, fov = 30;  // custom
    bool ortho = false;                     // custom
    int look = 0;  // 0 clay, 1 silhouette, 2 line art
    bool xray = false, wireframe = false, ground = true, transparent = false, turnaround = false;
    bool posed = true;  // in the document's pose (false: at rest)
  } screenshotDialog;
  // The Export dialog's options per mesh format (export_options.cpp), kept for the session.
  struct ExportDialog {
    io::MeshExportOptions obj, glb, rig, stl = stlDefaults();
    static io::MeshExportOptions stlDefaults() {
      io::MeshExportOptions o;
      o.up = io::kStlDefaultFrame.up;
      o.unit = io::kStlDefaultFrame.unit;
      return o;
    }
  } exportDialog;

  std::string status;
  bool statusIsError = false;
  float progress = -1;  // 0..1 shown in the status line; < 0: none
  std::optional<PendingQuestion> question;
  std::unique_ptr<ImportWindow> importWindow;  // File > Import animal, while open (import_window.h)
  std::string pathDialog;  // "open", "saveas", "export-obj", ... (empty: none)
  char pathBuffer[1024] = {};
  bool pathSelectName = false;  // on the dialog's first active frame: select the name, not the folder
  FolderListing pathListing;    // the folder the typed path points into
  std::string pathListingKey;   // which folder and extension pathListing is of
  bool pathChosen = false;      // the path came from the desktop's dialog: show it, not the field
  // The desktop's file dialog while it is open (file_dialogs.cpp): the editor keeps drawing and
  // asks it for its outcome once a frame.
  struct NativeDialog {
    std::unique_ptr<platform::FileDialog> dialog;
    std::string kind, initial;  // what openPathDialog was asked for
    bool saidMissing = false;   // the status line said once that there is none
  } native;
  // Key presses since the last frame, from our own GLFW callback: ImGui 1.86 has no input queue,
  // so a press and release within one frame would be lost (xdotool types that fast).
  struct KeyPress {
    int key = 0;
    bool ctrl = false, shift = false;
  };
  std::vector<KeyPress> keyPresses;
  // Left button presses since the last frame, with their own double-click flag (a second press
  // within the desktop's double-click time and a few pixels): under a software renderer a frame
  // can take longer than a double-click, and ImGui 1.86 would see its two presses as one.
  struct MousePress {
    glm::vec2 at{0};  // window pixels
    bool doubleClick = false, shift = false, ctrl = false, alt = false;
  };
  std::vector<MousePress> leftPresses;
  double lastPressSeconds = -1e9;
  glm::vec2 lastPressAt{0};
  bool lastPressDouble = false;  // the latest press was the second of a double-click
  std::uint64_t inputEvents = 0;  // GLFW input and window events so far (the frame loop draws after one)
  std::filesystem::path windowShot;  // read the window back after this frame renders (F12, tests)
  bool quitConfirmed = false;

  // Frame timing (ms), for the status line and --frame-times.
  double frameMs = 0;
  int frameCount = 0;
  std::vector<double> frameTimes;  // ms per frame after the first few (--frame-times)

  // Widget rectangles for tests (BM_EDITOR_LAYOUT), rewritten when they change.
  std::map<std::string, std::array<float, 4>> layout;
  void recordItem(const std::string& name);
  void recordPoint(const std::string& name, glm::vec2 p);

  void say(const std::string& message, bool error = false) {
    status = message;
    statusIsError = error;
  }
};

// Panels and their actions (one file each).
void drawMenuBar(EditorApp& app);
void drawPartSelectors(EditorApp& app);
void drawActionsPanel(EditorApp& app);
void drawTransformPanel(EditorApp& app);
void drawOutliner(EditorApp& app);  // the parts list on the right (outliner_panel.cpp)
// The ImGui window flags of the fixed panels (editor_app.cpp): not moved, no title, and no
// background of their own: the frame's clear is theirs (a blended quad the size of a panel cost a
// software renderer, llvmpipe, 5 ms a frame at 1400 x 860).
int fixedPanelFlags();
void drawViewport(EditorApp& app);  // input, picking, gizmo; the 3D render happens after ImGui
void drawDialogs(EditorApp& app);
// The mesh export options of the typed-path dialog `kind` ("export-obj", "-glb", "-stl"; others: none).
void drawExportOptions(EditorApp& app, const std::string& kind);
io::MeshExportOptions& exportOptionsFor(EditorApp& app, const std::string& kind);
void drawStatusBar(EditorApp& app);
void handleShortcuts(EditorApp& app);

// Actions shared by menus, keys and drag-and-drop (actions.cpp).
void reportResult(EditorApp& app, const CommandResult& r);
void openFile(EditorApp& app, const std::filesystem::path& file);  // asks about unsaved work
void saveFile(EditorApp& app, const std::filesystem::path& file = {});
void newFile(EditorApp& app);
void newFromAnimal(EditorApp& app, const std::string& animal);  // asks about unsaved work
// File dialogs (file_dialogs.cpp). openPathDialog asks for a file of `kind` ("open", "saveas",
// "export-obj", ...) starting at `initial`: in the desktop's dialog when there is one and they
// are on (BM_NATIVE_DIALOGS, else the settings), else in our typed-path dialog (dialogs.cpp).
// Exports and screenshots then show their options with the chosen path; a cancel changes nothing.
void openPathDialog(EditorApp& app, const std::string& kind, const std::string& initial);
void openTypedPathDialog(EditorApp& app, const std::string& kind, const std::string& initial);
bool nativeDialogsOn(const EditorApp& app);
const char* pathKindExtension(const std::string& kind);  // ".beast.json", ".obj", ...
void drawNativeDialog(EditorApp& app);      // polls the open one; a modal "waiting" note meanwhile
bool drawChosenPath(EditorApp& app);        // the chosen path and "Change..." (true: clicked)
void drawFileDialogsMenuItem(EditorApp& app);  // File > Desktop file dialogs
std::filesystem::path windowShotPath();     // F12: a new name in the documents folder
std::string suggestedPath(const EditorApp& app, const char* ext);  // beside the document, or in the documents folder
std::string openFolder(const EditorApp& app);  // the document's, else the last used folder, else the examples
void requestQuit(EditorApp& app);
void askIfUnsaved(EditorApp& app, const std::string& what, std::function<void()> then);
void rememberRecent(EditorApp& app, const std::filesystem::path& file);
void saveSettingsNow(EditorApp& app);

// Evaluation and drawing (scene.cpp).
void refreshEvaluation(EditorApp& app);
// The smooth view of the shown welded skin at the view's level, made again when the skin or the
// level changed; none while parts are dragged.
void refreshSmooth(EditorApp& app);
// Once no drag runs, `shown` is re-evaluated with the full skin stage (cached like the
// interactive one), so the settled view is the surface every export writes.
void refreshFinal(EditorApp& app);
render::DrawList sceneDrawList(const EditorApp& app);
// `shown` and `shownWelded` in the document's pose (or a pose drag's preview), made again when the
// pose or the evaluated state changed; the rest state when the pose is the rest pose.
void refreshPose(EditorApp& app);
// The rig of the evaluated state, made when first asked for (null: no state).
const PoseRig* poseRigOf(EditorApp& app);

// Pose mode (pose_mode.cpp).
void drawPoseMenu(EditorApp& app);
void togglePoseMode(EditorApp& app);
// The view's input in pose mode: a click selects the joint nearest the point under it, the rotate
// gizmo turns it; the joints are drawn over the view. Returns false when pose mode is off.
bool drawPoseView(EditorApp& app, glm::vec2 mouse, bool free);
glm::vec3 selectionTint(int order);
void renderScene(EditorApp& app);

// Silhouette (silhouette.cpp) and pictures (screenshot.cpp).
void buildSilhouette(EditorApp& app);
void destroySilhouette(EditorApp& app);
struct ScreenshotRequest {
  std::filesystem::path file;
  PictureOptions picture;  // as `beastmaster render` takes them (app/cli/creature_scene.h)
};
// The request the screenshot options make for `file`; the viewport's camera for "current".
ScreenshotRequest screenshotRequest(const EditorApp& app, const std::filesystem::path& file);
// The options under the Screenshot dialog's path field.
void drawScreenshotOptions(EditorApp& app);
// Draws the shown creature as `beastmaster render` would (the same picture code) and writes it.
CommandResult writeScreenshot(EditorApp& app, const ScreenshotRequest& r);
CommandResult writeWindowPng(EditorApp& app, const std::filesystem::path& file);

}  // namespace bm::app
