// beastmaster render PATH --png OUT.png [--view side|front|top|three-quarter] [--size WxH]
//                        [--xray] [--wireframe] [--silhouette] [--transparent]
//
// PATH is an animal folder (every part in its default placement, i.e. the animal's own space) or
// a creature document (each part placed by its transform about its pivot; connections are not
// evaluated yet). Renders headless through EGL and writes the PNG atomically: on any error it
// prints one line to stderr, exits non-zero and leaves no PNG behind.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "engine/document.h"
#include "io/document_io.h"
#include "io/library.h"
#include "io/png.h"
#include "render/camera.h"
#include "render/headless_context.h"
#include "render/offscreen.h"
#include "render/scene_renderer.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxImageSide = 16384;

struct RenderRequest {
  fs::path input;
  fs::path png;
  render::NamedView view = render::NamedView::ThreeQuarter;
  int width = 1024, height = 768;
  bool xray = false, wireframe = false, silhouette = false, transparent = false;
};

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "beastmaster render: %s\n", message.c_str());
  return code;
}

std::optional<int> parseSide(const std::string& s) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  int v = std::stoi(s);
  if (v < 1 || v > kMaxImageSide) return std::nullopt;
  return v;
}

// Returns an error message, or empty when the words make a request.
std::string parseArgs(const Words& args, RenderRequest& r) {
  bool havePng = false;
  std::vector<std::string> positional;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    // An option's value is the next word, unless that is another option.
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) return std::nullopt;
      return args[++i];
    };
    if (a == "--png") {
      auto v = value();
      if (!v || v->empty()) return "--png needs the output file, e.g. --png out.png";
      r.png = *v;
      havePng = true;
    } else if (a == "--view") {
      auto v = value();
      auto view = v ? render::namedViewFromName(*v) : std::nullopt;
      if (!view)
        return "--view " + (v ? "'" + *v + "'" : std::string("without a value")) +
               ": expected side, front, top or three-quarter";
      r.view = *view;
    } else if (a == "--size") {
      auto v = value();
      std::string s = v.value_or("");
      size_t x = s.find('x');
      std::optional<int> w = x == std::string::npos ? std::nullopt : parseSide(s.substr(0, x));
      std::optional<int> h = x == std::string::npos ? std::nullopt : parseSide(s.substr(x + 1));
      if (!w || !h)
        return "--size '" + s + "': expected WIDTHxHEIGHT, each 1.." + std::to_string(kMaxImageSide) +
               " pixels, e.g. 1024x768";
      r.width = *w;
      r.height = *h;
    } else if (a == "--xray") {
      r.xray = true;
    } else if (a == "--wireframe") {
      r.wireframe = true;
    } else if (a == "--silhouette") {
      r.silhouette = true;
    } else if (a == "--transparent") {
      r.transparent = true;
    } else if (a.rfind("--", 0) == 0) {
      return "unknown option '" + a + "' (see 'beastmaster help')";
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 1)
    return positional.empty() ? "expected PATH: an animal folder or a creature document (*.json)"
                              : "expected one PATH, got " + std::to_string(positional.size()) + ": '" +
                                    positional[0] + "', '" + positional[1] + "', ...";
  if (!havePng) return "--png OUT.png is required";
  r.input = positional[0];
  return {};
}

bool isUnder(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(dir, ec);
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi)
    if (fi == f.end() || *fi != *di) return false;
  return true;
}

const io::Problem* firstError(const io::Problems& problems, const std::vector<fs::path>& within) {
  for (const io::Problem& p : problems) {
    if (p.severity != io::Problem::Severity::Error) continue;
    if (within.empty()) return &p;
    for (const fs::path& d : within)
      if (isUnder(p.file, d)) return &p;
  }
  return nullptr;
}

int errorCount(const io::Problems& problems) {
  int n = 0;
  for (const io::Problem& p : problems) n += p.severity == io::Problem::Severity::Error ? 1 : 0;
  return n;
}

// What gets drawn: the parts (kept alive here) and the draw list pointing into them.
struct Scene {
  std::vector<std::shared_ptr<const PartAsset>> parts;
  render::DrawList list;
  void add(std::shared_ptr<const PartAsset> part, const glm::mat4& transform) {
    parts.push_back(part);
    list.skins.push_back({&part->skin, transform});
    for (const Bone& b : part->bones) list.bones.push_back({&b.mesh, transform});
  }
};

std::string loadAnimalScene(const fs::path& dir, Scene& scene) {
  io::LoadedAnimal a = io::loadAnimal(dir);
  if (const io::Problem* p = firstError(a.problems, {})) {
    int n = errorCount(a.problems);
    return p->str() + (n > 1 ? " (and " + std::to_string(n - 1) + " more; run 'beastmaster validate " +
                                   dir.string() + "')"
                             : "");
  }
  if (a.animal.parts.empty()) return dir.string() + ": the animal has no parts to draw";
  for (const auto& part : a.animal.parts) scene.add(part, glm::mat4(1.0f));
  return {};
}

std::string loadDocumentScene(const fs::path& file, Scene& scene, std::unique_ptr<io::LoadedLibrary>& lib) {
  io::LoadedDocument d = io::loadDocument(file);
  if (const io::Problem* p = firstError(d.problems, {})) return p->str();
  std::vector<fs::path> dirs = d.libraryDirs;
  for (const fs::path& extra : defaultLibraryDirs()) dirs.push_back(extra);
  lib = std::make_unique<io::LoadedLibrary>(io::loadLibrary(dirs));

  // Only the animals this document uses must load cleanly; a broken animal elsewhere in the
  // library does not stop the picture.
  std::vector<DocumentProblem> docProblems = checkDocument(lib->library, d.document);
  for (const DocumentProblem& dp : docProblems) {
    std::string line = file.string() + ": " + dp.field + ": " + dp.message;
    // An animal that failed to load is "unknown": say why it failed instead.
    for (const PartPlacement& pp : d.document.parts) {
      if (lib->library.find(pp.animal)) continue;
      for (const io::Problem& p : lib->problems)
        if (p.severity == io::Problem::Severity::Error &&
            p.file.find("/" + pp.animal + "/") != std::string::npos)
          return line + " (" + p.str() + ")";
    }
    return line;
  }
  std::vector<fs::path> used;
  for (const PartPlacement& pp : d.document.parts)
    if (auto it = lib->dirs.find(pp.animal); it != lib->dirs.end()) used.push_back(it->second);
  if (const io::Problem* p = firstError(lib->problems, used)) return p->str();
  if (d.document.parts.empty()) return file.string() + ": the document has no parts to draw";

  for (const PartPlacement& pp : d.document.parts) {
    const Animal* animal = lib->library.find(pp.animal);
    for (const auto& part : animal->parts)
      if (part->slot == pp.slot) scene.add(part, placementMatrix(pp, partPivot(*part)));
  }
  if (!d.document.connections.empty())
    std::fputs("note: connections are not evaluated yet; parts are drawn as placed\n", stderr);
  return {};
}

}  // namespace

int runRender(const Words& args) {
  RenderRequest req;
  if (std::string e = parseArgs(args, req); !e.empty()) return fail(e, 2);

  std::error_code ec;
  Scene scene;
  std::unique_ptr<io::LoadedLibrary> library;  // owns what a document's scene points into
  std::string error;
  if (fs::is_directory(req.input, ec)) {
    error = loadAnimalScene(req.input, scene);
  } else if (fs::is_regular_file(req.input, ec)) {
    if (req.input.extension() != ".json")
      return fail(req.input.string() + ": expected an animal folder or a creature document (*.json)");
    error = loadDocumentScene(req.input, scene, library);
  } else {
    return fail(req.input.string() + ": no such file or folder");
  }
  if (!error.empty()) return fail(error);

  render::HeadlessContextResult ctx = render::createHeadlessContext();
  if (!ctx.context) return fail(ctx.error);
  int code = 0;
  {
    render::SceneRendererResult renderer = render::SceneRenderer::create();
    if (!renderer.renderer) return fail(renderer.error);
    render::OffscreenResult target = render::createOffscreen({req.width, req.height, 4});
    if (!target.target) return fail(target.error);

    render::OrbitCamera cam = render::namedViewCamera(req.view);
    render::framePoints(cam, scene.list.worldPoints(), float(req.width) / float(req.height));
    render::RenderOptions o;
    o.xray = req.xray;
    o.wireframe = req.wireframe;
    o.silhouette = req.silhouette;
    if (req.transparent) o.background.a = 0.0f;
    target.target->bind();
    render::RenderStats stats =
        renderer.renderer->render(scene.list, cam, {0, 0, req.width, req.height}, o);
    if (!stats.glError.empty()) return fail("OpenGL reported " + stats.glError + " while drawing");
    std::vector<std::uint8_t> rgba = target.target->readRgba();
    io::WriteResult w = io::writePng(req.png, req.width, req.height, rgba);
    if (!w) code = fail(w.error);
    else
      std::printf("wrote %s (%dx%d, %s view, %zu parts)\n", req.png.string().c_str(), req.width, req.height,
                  std::string(render::namedViewName(req.view)).c_str(), scene.parts.size());
  }  // GL objects go before the context
  return code;
}

}  // namespace bm::app
