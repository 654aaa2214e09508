// The editor window: GLFW + Dear ImGui around the scene renderer. This first version shows the
// animal library: pick an animal, look at it from any side with Maya or Blender navigation,
// switch clay / x-ray / wireframe / silhouette. Part selectors, gizmos and connections build on
// it (issue 6).
#define GLFW_INCLUDE_NONE
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/cli/commands.h"
#include "app/editor/navigation.h"
#include "io/library.h"
#include "render/scene_renderer.h"

namespace bm::app {
namespace {

std::string g_glfwError;
void onGlfwError(int code, const char* what) {
  g_glfwError = std::to_string(code) + ": " + (what ? what : "");
}

struct EditorState {
  io::LoadedLibrary lib;
  int animalIndex = 0;
  render::OrbitCamera camera = render::namedViewCamera(render::NamedView::ThreeQuarter);
  render::RenderOptions options;
  NavigationStyle navigation = NavigationStyle::Maya;
  DragKind drag = DragKind::None;
  glm::vec2 lastMouse{0};
  bool frameRequested = true;
  std::string status;
};

const Animal* currentAnimal(const EditorState& s) {
  if (s.lib.library.animals.empty()) return nullptr;
  return &s.lib.library.animals[static_cast<size_t>(s.animalIndex) % s.lib.library.animals.size()];
}

render::DrawList drawListFor(const Animal* a) {
  render::DrawList list;
  if (!a) return list;
  for (const auto& part : a->parts) {
    list.skins.push_back({&part->skin, glm::mat4(1.0f), glm::vec3(1.0f)});
    for (const Bone& b : part->bones) list.bones.push_back({&b.mesh, glm::mat4(1.0f), glm::vec3(1.0f)});
  }
  return list;
}

void setView(EditorState& s, render::NamedView v) {
  render::OrbitCamera named = render::namedViewCamera(v);
  s.camera.yawDegrees = named.yawDegrees;
  s.camera.pitchDegrees = named.pitchDegrees;
  s.camera.projection = named.projection;
  s.frameRequested = true;
}

constexpr float kPanelWidth = 300.0f;

void drawPanel(EditorState& s) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, ImGui::GetIO().DisplaySize.y));
  ImGui::Begin("beastmaster", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const auto& animals = s.lib.library.animals;
  if (animals.empty()) {
    ImGui::TextWrapped("No animals found. Put animal folders under assets/animals or set "
                       "BEASTMASTER_LIBRARY.");
  } else {
    ImGui::TextUnformatted("Animal");
    const Animal* cur = currentAnimal(s);
    if (ImGui::BeginCombo("##animal", cur->info.name.c_str())) {
      for (size_t i = 0; i < animals.size(); ++i) {
        bool selected = static_cast<int>(i) == s.animalIndex;
        if (ImGui::Selectable(animals[i].info.name.c_str(), selected)) {
          s.animalIndex = static_cast<int>(i);
          s.frameRequested = true;
        }
      }
      ImGui::EndCombo();
    }
    ImGui::Text("%zu parts, %s", cur->parts.size(), std::string(stanceName(cur->info.stance)).c_str());
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Display");
  ImGui::Checkbox("X-ray bones (X)", &s.options.xray);
  ImGui::Checkbox("Wireframe (Z)", &s.options.wireframe);
  ImGui::Checkbox("Silhouette (S)", &s.options.silhouette);
  ImGui::Checkbox("Grid (G)", &s.options.grid.show);
  ImGui::Separator();
  ImGui::TextUnformatted("View");
  if (ImGui::Button("Front (1)")) setView(s, render::NamedView::Front);
  ImGui::SameLine();
  if (ImGui::Button("Side (3)")) setView(s, render::NamedView::Side);
  ImGui::SameLine();
  if (ImGui::Button("Top (7)")) setView(s, render::NamedView::Top);
  if (ImGui::Button("Three-quarter")) setView(s, render::NamedView::ThreeQuarter);
  ImGui::SameLine();
  if (ImGui::Button("Frame (F)")) s.frameRequested = true;
  bool ortho = s.camera.projection == render::Projection::Orthographic;
  if (ImGui::Checkbox("Orthographic (5)", &ortho))
    s.camera.projection = ortho ? render::Projection::Orthographic : render::Projection::Perspective;
  ImGui::Separator();
  ImGui::TextUnformatted("Navigation");
  int nav = s.navigation == NavigationStyle::Maya ? 0 : 1;
  ImGui::RadioButton("Maya (Alt + mouse)", &nav, 0);
  ImGui::RadioButton("Blender (middle mouse)", &nav, 1);
  s.navigation = nav == 0 ? NavigationStyle::Maya : NavigationStyle::Blender;
  ImGui::Separator();
  ImGui::TextWrapped("%s", s.status.c_str());
  ImGui::End();
}

void handleKeys(EditorState& s) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  // ImGui 1.86 indexes keys by the GLFW key codes its backend writes.
  if (ImGui::IsKeyPressed(GLFW_KEY_F)) s.frameRequested = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_X)) s.options.xray = !s.options.xray;
  if (ImGui::IsKeyPressed(GLFW_KEY_Z)) s.options.wireframe = !s.options.wireframe;
  if (ImGui::IsKeyPressed(GLFW_KEY_S)) s.options.silhouette = !s.options.silhouette;
  if (ImGui::IsKeyPressed(GLFW_KEY_G)) s.options.grid.show = !s.options.grid.show;
  if (ImGui::IsKeyPressed(GLFW_KEY_1) || ImGui::IsKeyPressed(GLFW_KEY_KP_1)) setView(s, render::NamedView::Front);
  if (ImGui::IsKeyPressed(GLFW_KEY_3) || ImGui::IsKeyPressed(GLFW_KEY_KP_3)) setView(s, render::NamedView::Side);
  if (ImGui::IsKeyPressed(GLFW_KEY_7) || ImGui::IsKeyPressed(GLFW_KEY_KP_7)) setView(s, render::NamedView::Top);
  if (ImGui::IsKeyPressed(GLFW_KEY_5) || ImGui::IsKeyPressed(GLFW_KEY_KP_5))
    s.camera.projection = s.camera.projection == render::Projection::Orthographic
                              ? render::Projection::Perspective
                              : render::Projection::Orthographic;
}

void handleMouse(EditorState& s, int viewportHeight) {
  ImGuiIO& io = ImGui::GetIO();
  glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
  MouseButtons b{io.MouseDown[0], io.MouseDown[2], io.MouseDown[1]};
  Modifiers m{io.KeyAlt, io.KeyShift, io.KeyCtrl};
  bool overViewport = !io.WantCaptureMouse;
  if (s.drag == DragKind::None && overViewport) s.drag = dragKindFor(s.navigation, b, m);
  if (!b.left && !b.middle && !b.right) s.drag = DragKind::None;
  if (s.drag != DragKind::None) applyDrag(s.camera, s.drag, mouse - s.lastMouse, viewportHeight);
  if (overViewport && io.MouseWheel != 0.0f) applyWheel(s.camera, io.MouseWheel);
  s.lastMouse = mouse;
}

}  // namespace

int runEditor(const Words& args) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "beastmaster: cannot open a window (no display: %s); the headless commands "
                 "work without one: beastmaster help\n",
                 g_glfwError.c_str());
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(1400, 900, "beastmaster", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "beastmaster: cannot create an OpenGL 3.3 window (%s)\n", g_glfwError.c_str());
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // window layout is fixed; settings live in our config
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  auto created = render::SceneRenderer::create();
  if (!created.renderer) {
    std::fprintf(stderr, "beastmaster: the renderer failed to start: %s\n", created.error.c_str());
    return 1;
  }
  render::SceneRenderer& renderer = *created.renderer;

  EditorState s;
  s.lib = io::loadLibrary(defaultLibraryDirs());
  s.status = std::to_string(s.lib.library.animals.size()) + " animals loaded";
  if (!s.lib.problems.empty())
    s.status += "; " + std::to_string(s.lib.problems.size()) +
                " problems (run 'beastmaster validate' for the report)";
  for (const std::string& a : args) {
    for (size_t i = 0; i < s.lib.library.animals.size(); ++i)
      if (s.lib.library.animals[i].info.id == a) s.animalIndex = static_cast<int>(i);
  }

  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();

    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    float scale = ImGui::GetIO().DisplayFramebufferScale.x;
    int panel = static_cast<int>(kPanelWidth * scale);
    render::Viewport vp{panel, 0, std::max(1, fbw - panel), std::max(1, fbh)};

    drawPanel(s);
    handleKeys(s);
    handleMouse(s, vp.height);

    render::DrawList list = drawListFor(currentAnimal(s));
    if (s.frameRequested) {
      render::frameBounds(s.camera, list.worldBounds(), float(vp.width) / float(vp.height));
      s.frameRequested = false;
    }
    ImGui::Render();
    glViewport(0, 0, fbw, fbh);
    glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer.render(list, s.camera, vp, s.options);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window);
  }

  created.renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace bm::app
