// The editor window: start-up (settings, library, document or crash recovery), the frame loop
// and shutdown. Panels live in their own files and share only the EditorApp context.
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "app/cli/commands.h"
#include "app/editor/editor_app.h"

#include "engine/text.h"
#include "engine/skin/skin_stage.h"
#include "io/atomic_file.h"
#include "io/png.h"

namespace bm::app {
namespace fs = std::filesystem;
namespace {

std::string g_glfwError;
void onGlfwError(int code, const char* what) { g_glfwError = std::to_string(code) + ": " + (what ? what : ""); }

// Every input and window event counts: the frame loop draws only after one (redraw on demand).
void countEvent(GLFWwindow* w) {
  if (auto* app = static_cast<EditorApp*>(glfwGetWindowUserPointer(w))) ++app->inputEvents;
}

std::vector<std::string> g_dropped;
void onDrop(GLFWwindow* w, int count, const char** paths) {
  countEvent(w);
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}
void onClose(GLFWwindow* w) {
  glfwSetWindowShouldClose(w, GLFW_FALSE);
  countEvent(w);
  if (auto* app = static_cast<EditorApp*>(glfwGetWindowUserPointer(w))) requestQuit(*app);
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  countEvent(w);
  if (action == GLFW_RELEASE) return;
  if (auto* app = static_cast<EditorApp*>(glfwGetWindowUserPointer(w)))
    app->keyPresses.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

// A double-click: the second press within the desktop's usual double-click time (GTK's default)
// and ImGui's distance.
constexpr double kDoubleClickSeconds = 0.4;
constexpr float kDoubleClickPixels = 6;

void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  countEvent(w);
  auto* app = static_cast<EditorApp*>(glfwGetWindowUserPointer(w));
  if (!app || button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  const double t = glfwGetTime();
  EditorApp::MousePress p;
  p.at = glm::vec2(float(x), float(y));
  // A third press starts over: triple-clicks are two clicks, not two double-clicks.
  p.doubleClick = !app->lastPressDouble && t - app->lastPressSeconds < kDoubleClickSeconds &&
                  glm::length(p.at - app->lastPressAt) <= kDoubleClickPixels;
  p.shift = (mods & GLFW_MOD_SHIFT) != 0;
  p.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  p.alt = (mods & GLFW_MOD_ALT) != 0;
  app->lastPressSeconds = t;
  app->lastPressAt = p.at;
  app->lastPressDouble = p.doubleClick;
  app->leftPresses.push_back(p);
}

// Installed before ImGui's backend, which chains to those it installs too (focus, enter, buttons,
// wheel, characters); 1.86 reads the cursor position itself, so that one is ours alone.
void installEventCounters(GLFWwindow* w) {
  glfwSetKeyCallback(w, onKey);
  glfwSetCursorPosCallback(w, [](GLFWwindow* x, double, double) { countEvent(x); });
  glfwSetMouseButtonCallback(w, onMouseButton);
  glfwSetScrollCallback(w, [](GLFWwindow* x, double, double) { countEvent(x); });
  glfwSetCharCallback(w, [](GLFWwindow* x, unsigned) { countEvent(x); });
  glfwSetCursorEnterCallback(w, [](GLFWwindow* x, int) { countEvent(x); });
  glfwSetWindowFocusCallback(w, [](GLFWwindow* x, int) { countEvent(x); });
  glfwSetWindowSizeCallback(w, [](GLFWwindow* x, int, int) { countEvent(x); });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* x, int, int) { countEvent(x); });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* x) { countEvent(x); });
}

double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool parseArgs(const Words& args, EditorOptions& o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--screenshot-on-exit" && i + 1 < args.size()) o.screenshotOnExit = args[++i];
    else if (a == "--frame-times") o.reportFrameTimes = true;
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "beastmaster: unknown editor option '%s' (try 'beastmaster help')\n", a.c_str());
      return false;
    } else if (o.openFile.empty()) o.openFile = a;
    else {
      std::fprintf(stderr, "beastmaster: one document at a time ('%s' is extra)\n", a.c_str());
      return false;
    }
  }
  if (const char* l = std::getenv("BM_EDITOR_LAYOUT"); l && *l) o.layoutFile = l;
  return true;
}

void writeLayout(EditorApp& app, std::string& last) {
  if (app.options.layoutFile.empty()) return;
  std::ostringstream ss;
  for (const auto& [name, r] : app.layout) ss << name << ' ' << int(r[0]) << ' ' << int(r[1]) << ' ' << int(r[2]) << ' ' << int(r[3]) << '\n';
  ss << "status " << (app.statusIsError ? "error " : "ok ") << app.status.substr(0, app.status.find('\n')) << '\n';
  // What is selected, item by item ("group:" for a whole group), and the part highlighted.
  ss << "selection";
  const auto groups = selectionGroups(app.model);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    ss << (i ? " | " : " ") << (app.model.selection[i].group ? "group:" : "");
    for (std::size_t k = 0; k < groups[i].size(); ++k) ss << (k ? "+" : "") << slotName(groups[i][k]);
  }
  ss << '\n';
  const std::optional<Slot> hover = app.view.hoverInList ? app.view.hoverInList : app.view.hoverInView;
  ss << "hover " << (hover ? std::string(slotName(*hover)) : "none") << '\n';
  ss << "undo " << app.model.history.undoCount() << '\n';
  // Pose mode, the selected joint and how many joints the shown pose turns.
  ss << "posemode " << (app.pose.on ? "on" : "off") << " joint " << (app.pose.joint.empty() ? "none" : app.pose.joint)
     << " posed " << app.model.current.doc.pose.size() << '\n';
  // The first selected part's length and thickness (docs/formats.md, "Length and thickness").
  if (!app.model.selection.empty())
    if (const PartPlacement* p = app.model.current.doc.find(app.model.selection[0].part))
      ss << "proportions " << slotName(p->slot) << ' ' << formatG(p->length) << ' ' << formatG(p->thickness) << '\n';
  if (ss.str() != last) {
    last = ss.str();
    io::writeFileAtomic(app.options.layoutFile, last);
  }
  app.layout.clear();
}

void startUp(EditorApp& app) {
  app.settingsFile = io::configDir().empty() ? fs::path() : io::configDir() / "settings.json";
  if (!app.settingsFile.empty()) {
    io::LoadedSettings s = io::loadSettings(app.settingsFile);
    app.settings = s.settings;
    if (!s.problems.empty()) app.say(s.problems.front().str(), true);
  }
  app.view.navigation = app.settings.navigation == "blender" ? NavigationStyle::Blender : NavigationStyle::Maya;
  app.model.mirror = app.settings.mirror;
  app.model.snapToSocket = app.settings.snapToSocket;
  app.model.matchSizes = app.settings.matchSizes;
  app.model.keepPosture = app.settings.keepPosture;
  app.model.autoStand = app.settings.autoStand;
  app.view.options.grid.show = true;  // the ground the creature stands on (G hides it)
  app.autosave.dir = io::stateDir();

  app.baseLibraryDirs = defaultLibraryDirs();
  app.lib = io::loadLibrary(app.baseLibraryDirs);
  app.model.library = &app.lib.library;
  std::string msg = std::to_string(app.lib.library.animals.size()) + " animals loaded";
  if (!app.lib.problems.empty())
    msg += "; " + std::to_string(app.lib.problems.size()) + " problems (run 'beastmaster validate' for the report)";
  if (app.status.empty()) app.say(msg);
  buildSilhouette(app);

  if (!app.options.openFile.empty()) openFile(app, app.options.openFile);
  if (auto rec = pendingRecovery(app.autosave)) {
    PendingQuestion q;
    q.title = "Recover unsaved work?";
    q.text = "The last session ended without saving" +
             (rec->source.empty() ? std::string(" a new creature") : " changes to " + rec->source.string()) +
             ". Recover that work?";
    Recovery r = *rec;
    q.answers.push_back({"Recover", [&app, r] {
                           reportResult(app, recover(app.model, app.file, r));
                           app.view.frameRequested = true;
                         }});
    q.enterAnswer = 0;  // recovering loses nothing; Discard must be chosen
    q.answers.push_back({"Discard", [&app] {
                           clearAutosave(app.autosave);
                           app.say("discarded the unsaved work of the last session");
                         }});
    app.question = std::move(q);
  }
}

}  // namespace

int fixedPanelFlags() {
  return ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;
}

void EditorApp::recordItem(const std::string& name) {
  // A window's first frame (a popup or dialog just opened) is laid out hidden, before its size
  // and place are final: a driver that clicked where it said would miss.
  if (options.layoutFile.empty() || ImGui::IsWindowAppearing()) return;
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  layout[name] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void EditorApp::recordPoint(const std::string& name, glm::vec2 p) {
  if (options.layoutFile.empty()) return;
  layout[name] = {p.x, p.y, 0, 0};
}

namespace {

// The application icon: installed beside the program (<prefix>/share/icons), else the source
// tree's. A window without one is no error.
void setWindowIcon(GLFWwindow* window) {
  std::error_code exeError, ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", exeError);
  for (const std::filesystem::path& f :
       {(exeError ? std::filesystem::path() : exe.parent_path()) / "../share/icons/hicolor/256x256/apps/org.beastmaster.Beastmaster.png",
        std::filesystem::path(BM_SOURCE_DIR) / "app/desktop/beastmaster.png"}) {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgba;
    std::string error;
    if (!std::filesystem::is_regular_file(f, ec) || !io::readPng(f, w, h, rgba, error)) continue;
    GLFWimage image{w, h, rgba.data()};
    glfwSetWindowIcon(window, 1, &image);
    return;
  }
}

// Frames left out of --frame-times: the first ones load the library and fill the driver's caches.
constexpr int kWarmUpFrames = 11;

// --frame-times: median, 95th percentile and worst frame, so that a few slow frames (an
// evaluation, a dialog opening) show instead of vanishing in a mean.
void printFrameTimes(EditorApp& app) {
  std::vector<double>& t = app.frameTimes;
  if (t.empty()) return;
  std::sort(t.begin(), t.end());
  auto at = [&](double q) { return t[std::min(t.size() - 1, static_cast<std::size_t>(q * double(t.size())))]; };
  std::printf("frame time: median %.2f ms, p95 %.2f ms, max %.2f ms over %zu frames (last evaluation %.1f ms)\n",
              at(0.5), at(0.95), t.back(), t.size(), app.lastEvaluationMs);
}

// One frame: input, panels, evaluation, the scene and the UI drawn, the layout file written.
void drawFrame(EditorApp& app, std::string& lastLayout) {
  double t0 = nowSeconds();
  for (const std::string& f : g_dropped) {
    const std::string ext = fs::path(f).extension().string();
    if ((ext == ".glb" || ext == ".gltf") && !app.importWindow) startImport(app, f);  // a model: File > Import animal
    else openFile(app, f);
  }
  g_dropped.clear();

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ImGuiIO& io = ImGui::GetIO();

  drawMenuBar(app);
  ImGui::SetNextWindowPos(ImVec2(0, Layout::kMenuHeight));
  ImGui::SetNextWindowSize(ImVec2(Layout::kPanelWidth, io.DisplaySize.y - Layout::kMenuHeight - Layout::kStatusHeight));
  ImGui::Begin("##creature", nullptr, fixedPanelFlags() | ImGuiWindowFlags_NoScrollbar);
  drawPartSelectors(app);
  drawActionsPanel(app);
  drawTransformPanel(app);
  ImGui::End();
  drawOutliner(app);
  handleShortcuts(app);
  drawViewport(app);
  drawDialogs(app);  // reads keyPresses too (Enter)
  drawImportWindow(app);
  app.keyPresses.clear();
  app.leftPresses.clear();
  drawStatusBar(app);
  refreshEvaluation(app);
  refreshFinal(app);
  refreshSmooth(app);

  ImGui::Render();
  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(app.window, &fbw, &fbh);
  glViewport(0, 0, fbw, fbh);
  // The panels' background is this clear (fixedPanelFlags); the view clears its own rectangle.
  const ImVec4 panel = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
  glClearColor(panel.x, panel.y, panel.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderScene(app);
  renderImportPreview(app);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (app.quitConfirmed && !app.options.screenshotOnExit.empty()) app.windowShot = app.options.screenshotOnExit;
  if (!app.windowShot.empty()) {
    reportResult(app, writeWindowPng(app, app.windowShot));
    app.windowShot.clear();
  }
  writeLayout(app, lastLayout);
  if (app.options.reportFrameTimes) glFinish();
  double t1 = nowSeconds();
  glfwSwapBuffers(app.window);

  app.frameMs = 0.9 * app.frameMs + 0.1 * (t1 - t0) * 1000.0;
  if (app.frameCount++ >= kWarmUpFrames && app.options.reportFrameTimes) app.frameTimes.push_back((t1 - t0) * 1000.0);
}

// Redraw on demand. A frame is drawn after input or a window event, for a few frames after it
// (ImGui settles a popup or a hover over two; a change of the document shows after its
// evaluation, and its parts' places are recorded the frame after), every frame while a drag runs,
// once more when input has rested (the view multisampled), and when the desktop's file dialog
// has answered. Otherwise the loop sleeps in glfwWaitEventsTimeout, waking only to autosave and
// to ask an open file dialog: an idle editor draws nothing.
constexpr int kFramesAfterInput = 3;
constexpr int kFramesAfterChange = 2;
// How often an idle editor wakes (without drawing) to autosave on time (Autosave::kIntervalSeconds)
// and to ask an open desktop file dialog whether it has answered (a tenth of a second is
// as soon as a person sees).
constexpr double kIdleWakeSeconds = 1.0;
constexpr double kDialogPollSeconds = 0.1;
// While input comes the view is drawn at one sample; this long after the last input one more
// frame draws it multisampled (scene.cpp), a pause too short to notice between moving the
// pointer and looking.
constexpr double kSettleSeconds = 0.25;

// What a frame can change without new input; a difference asks for more frames.
struct FrameMark {
  std::uint64_t revision = 0;
  const void* shown = nullptr;
  std::string status;
  bool question = false, pathDialog = false, nativeDialog = false, importWindow = false;
  bool operator==(const FrameMark& o) const {
    return revision == o.revision && shown == o.shown && status == o.status && question == o.question &&
           pathDialog == o.pathDialog && nativeDialog == o.nativeDialog && importWindow == o.importWindow;
  }
};
FrameMark markOf(const EditorApp& app) {
  return {app.model.revision, app.shown.get(), app.status, app.question.has_value(), !app.pathDialog.empty(),
          app.native.dialog != nullptr, app.importWindow != nullptr};
}

bool dragging(const EditorApp& app) {
  return app.activeDrag || app.view.drag != DragKind::None || app.view.press;
}

// How long an idle loop may sleep: until the file dialog is asked again, the view is to settle,
// or the autosave is due.
double sleepSeconds(const EditorApp& app, bool unsettled, double lastInput) {
  // An import running in the background shows its progress as often as a dialog is asked.
  double s = app.native.dialog || importBusy(app) ? kDialogPollSeconds : kIdleWakeSeconds;
  if (unsettled) s = std::min(s, std::max(0.0, lastInput + kSettleSeconds - nowSeconds()));
  return s;
}

void runFrames(EditorApp& app) {
  std::string lastLayout;
  int framesLeft = kFramesAfterInput;  // the first frames load and lay out
  std::uint64_t seenEvents = app.inputEvents;
  double lastInput = nowSeconds();
  bool unsettled = true;  // the view was last drawn at one sample
  while (!app.quitConfirmed) {
    if (framesLeft > 0 || dragging(app)) glfwPollEvents();
    else glfwWaitEventsTimeout(sleepSeconds(app, unsettled, lastInput));
    const double now = nowSeconds();
    if (app.inputEvents != seenEvents) {
      seenEvents = app.inputEvents;
      framesLeft = kFramesAfterInput;
      lastInput = now;
    }
    if (!g_dropped.empty()) framesLeft = kFramesAfterInput;
    if (app.native.dialog && app.native.dialog->poll().state != platform::DialogState::Pending)
      framesLeft = std::max(framesLeft, 1);
    // An import's outcome is drawn at once; while it runs, its progress at each wake.
    if (pollImport(app)) framesLeft = std::max(framesLeft, kFramesAfterChange);
    else if (importBusy(app)) framesLeft = std::max(framesLeft, 1);
    if (std::string e = autosaveIfDue(app.model, app.file, app.autosave, nowSeconds()); !e.empty()) {
      app.say(e, true);
      framesLeft = std::max(framesLeft, 1);
    }
    app.settledView = !dragging(app) && now - lastInput >= kSettleSeconds;
    if (framesLeft == 0 && !dragging(app) && !(unsettled && app.settledView)) continue;
    const FrameMark before = markOf(app);
    drawFrame(app, lastLayout);
    unsettled = !app.settledView;
    framesLeft = std::max(0, framesLeft - 1);
    if (!(markOf(app) == before)) framesLeft = std::max(framesLeft, kFramesAfterChange);
  }
}

}  // namespace

int runEditor(const Words& args) {
  EditorApp app;
  if (!parseArgs(args, app.options)) return 2;
  if (!app.options.openFile.empty() && !fs::is_regular_file(app.options.openFile)) {
    std::fprintf(stderr, "beastmaster: %s is not a file\n", app.options.openFile.c_str());
    return 2;
  }
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "beastmaster: cannot open a window (no display: %s); the headless commands "
                 "work without one: beastmaster help\n",
                 g_glfwError.c_str());
    return 1;
  }
  {
    io::LoadedSettings s = io::configDir().empty() ? io::LoadedSettings{} : io::loadSettings(io::configDir() / "settings.json");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // the 3D view alone is multisampled (render/view_target.h)
    // The desktop entry's StartupWMClass, so a dock groups the window under the installed icon.
    glfwWindowHintString(GLFW_X11_CLASS_NAME, "beastmaster");
    glfwWindowHintString(GLFW_X11_INSTANCE_NAME, "beastmaster");
    app.window = glfwCreateWindow(s.settings.windowWidth, s.settings.windowHeight, "beastmaster", nullptr, nullptr);
  }
  if (!app.window) {
    std::fprintf(stderr, "beastmaster: cannot create an OpenGL 3.3 window (%s)\n", g_glfwError.c_str());
    glfwTerminate();
    return 1;
  }
  setWindowIcon(app.window);
  glfwMakeContextCurrent(app.window);
  glfwSwapInterval(app.options.reportFrameTimes ? 0 : 1);
  glfwSetWindowUserPointer(app.window, &app);
  glfwSetDropCallback(app.window, onDrop);
  glfwSetWindowCloseCallback(app.window, onClose);
  installEventCounters(app.window);  // before ImGui's backend, which chains to them

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; settings live in our own file
  // A steady text cursor: a blinking one would need a frame every half second in an idle editor.
  ImGui::GetIO().ConfigInputTextCursorBlink = false;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(app.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  auto created = render::SceneRenderer::create();
  if (!created.renderer) {
    std::fprintf(stderr, "beastmaster: the renderer failed to start: %s\n", created.error.c_str());
    return 1;
  }
  app.renderer = std::move(created.renderer);
  // The interactive skin stage: no report-only measurements, so live re-connection fits a frame.
  app.evaluator = Evaluator(skinStageInteractive);
  app.finalEvaluator = Evaluator(skinStage);
  startUp(app);

  runFrames(app);
  if (app.options.reportFrameTimes) printFrameTimes(app);

  int ww = 0, wh = 0;
  glfwGetWindowSize(app.window, &ww, &wh);
  if (ww >= 320 && wh >= 240) {
    app.settings.windowWidth = ww;
    app.settings.windowHeight = wh;
  }
  saveSettingsNow(app);
  clearAutosave(app.autosave);  // a clean exit: nothing to recover

  destroySilhouette(app);
  app.viewTarget.reset();
  app.renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(app.window);
  glfwTerminate();
  return 0;
}

}  // namespace bm::app
