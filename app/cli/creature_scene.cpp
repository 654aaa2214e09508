#include "app/cli/creature_scene.h"

#include "engine/skin/creature_surface.h"
#include "engine/skin/limit_surface.h"
#include "engine/skin/subdivide.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <tuple>
#include <vector>

#include "app/cli/commands.h"
#include "engine/creature/size_match.h"
#include "io/png.h"
#include "render/headless_context.h"
#include "render/offscreen.h"
#include "render/picture.h"
#include "render/text.h"
#include "render/turnaround.h"
#include "io/font_file.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

bool isUnder(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(dir, ec);
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi)
    if (fi == f.end() || *fi != *di) return false;
  return true;
}

const io::Problem* firstErrorUnder(const io::Problems& problems, const fs::path& dir) {
  for (const io::Problem& p : problems)
    if (p.severity == io::Problem::Severity::Error && isUnder(p.file, dir)) return &p;
  return nullptr;
}

// The first error of an animal folder named `id` under any library dir (it failed to load, so
// the library has no folder for it).
const io::Problem* whyAnimalMissing(const io::LoadedLibrary& lib, const std::string& id) {
  for (const io::Problem& p : lib.problems)
    if (p.severity == io::Problem::Severity::Error && p.file.find("/" + id + "/") != std::string::npos) return &p;
  return nullptr;
}

}  // namespace

std::string loadCreature(const fs::path& file, LoadedCreature& out, SkinStage skin, int subdivide) {
  out.document = io::loadDocument(file);
  for (const io::Problem& p : out.document.problems)
    if (p.severity == io::Problem::Severity::Error) return p.str();
  Document& doc = out.document.document;
  if (doc.parts.empty()) return file.string() + ": parts: the document has no parts";

  // The document's folders first, then the defaults; a folder named twice is loaded once (a second
  // load would report each of its animals as a duplicate id).
  std::vector<fs::path> dirs, seen;
  std::vector<fs::path> candidates = out.document.libraryDirs;
  for (size_t i = 0; i < candidates.size(); ++i) {
    std::error_code ec;
    if (!fs::is_directory(candidates[i], ec))
      return file.string() + ": library[" + std::to_string(i) + "]: folder '" + candidates[i].string() +
             "' not found (relative to the document)";
  }
  for (const fs::path& extra : defaultLibraryDirs()) {
    std::error_code ec;
    if (fs::is_directory(extra, ec)) candidates.push_back(extra);
    else out.warnings.push_back("library folder '" + extra.string() + "' (BEASTMASTER_LIBRARY) not found; skipped");
  }
  for (const fs::path& d : candidates) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(d, ec);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    dirs.push_back(d);
  }
  out.libraryDirs = dirs;
  out.library = std::make_unique<io::LoadedLibrary>(io::loadLibrary(dirs));
  const io::LoadedLibrary& lib = *out.library;

  for (const DocumentProblem& dp : checkDocument(lib.library, doc)) {
    std::string line = file.string() + ": " + dp.field + ": " + dp.message;
    // "parts[i].animal" of an animal that failed to load: say why it failed.
    for (size_t i = 0; i < doc.parts.size(); ++i) {
      std::string prefix = "parts[" + std::to_string(i) + "]";
      if (dp.field.compare(0, prefix.size(), prefix) != 0 || lib.library.find(doc.parts[i].animal)) continue;
      if (const io::Problem* p = whyAnimalMissing(lib, doc.parts[i].animal)) return line + " (" + p->str() + ")";
    }
    return line;
  }
  // Only the animals this document uses must load cleanly; a broken animal elsewhere in the
  // library does not stop it.
  for (const PartPlacement& pp : doc.parts)
    if (auto it = lib.dirs.find(pp.animal); it != lib.dirs.end())
      if (const io::Problem* p = firstErrorUnder(lib.problems, it->second)) return p->str();

  // Parts the file gives no scale (written by hand) are sized to their sockets, as on arrival.
  for (Slot s : fitUnscaledParts(lib.library, doc, out.document.withoutScale))
    out.warnings.push_back(std::string(slotName(s)) + ": the document gives no scale; sized to its socket at " +
                           std::to_string(doc.find(s)->scale));
  const Library* assembleFrom = &lib.library;
  if (subdivide > 0) {
    std::vector<std::string> problems;
    out.subdivided = std::make_unique<Library>(subdividedLibrary(lib.library, subdivide, &problems));
    if (!problems.empty()) return file.string() + ": --subdivide " + std::to_string(subdivide) + ": " + problems.front();
    assembleFrom = out.subdivided.get();
  }
  out.evaluation = evaluate(*assembleFrom, doc, {}, skin);
  if (!out.evaluation.problems.empty()) {
    const DocumentProblem& dp = out.evaluation.problems.front();
    return file.string() + ": " + dp.field + ": " + dp.message;
  }
  if (!out.evaluation.state) return file.string() + ": the document could not be evaluated";
  out.welded = mergeCreature(*out.evaluation.state);
  return {};
}

render::DrawList creatureDrawList(const CreatureState& state, const QuadMesh* welded) {
  render::DrawList list;
  if (welded) list.skins.push_back({welded, glm::mat4(1.0f)});
  for (Slot s : allPartSlots()) {
    const PartState* p = state.part(s);
    if (!p) continue;
    if (!welded) list.skins.push_back({&p->skin, glm::mat4(1.0f)});
    for (const BoneState& b : p->bones) list.bones.push_back({&b.mesh, glm::mat4(1.0f)});
  }
  return list;
}

namespace {

// Angles and fields of view the options take, in degrees.
constexpr float kMaxYaw = 360.0f;
constexpr float kMinFov = 5.0f, kMaxFov = 120.0f;  // a long lens to a wide one

std::optional<float> parseDegrees(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

bool parsePictureOption(const std::vector<std::string>& args, size_t& i, PictureOptions& o, std::string& error) {
  const std::string& a = args[i];
  auto value = [&]() -> std::optional<std::string> {
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0 || args[i + 1].empty()) return std::nullopt;
    return args[++i];
  };
  if (a == "--view") {
    auto v = value();
    auto view = v ? render::namedViewFromName(*v) : std::nullopt;
    if (!view)
      error = "--view " + (v ? "'" + *v + "'" : std::string("without a value")) + ": expected " +
              render::namedViewList();
    else
      o.view = *view;
    return true;
  }
  if (a == "--yaw" || a == "--pitch" || a == "--fov") {
    const std::string v = value().value_or("");
    const std::optional<float> d = parseDegrees(v);
    if (a == "--yaw" && (!d || std::abs(*d) > kMaxYaw))
      error = "--yaw '" + v + "': expected degrees around the creature, -360 to 360 (0 looks at its face, -90 at its right side)";
    else if (a == "--pitch" && (!d || std::abs(*d) > 90.0f))
      error = "--pitch '" + v + "': expected degrees above the horizon, -90 to 90 (90 looks straight down)";
    else if (a == "--fov" && (!d || *d < kMinFov || *d > kMaxFov))
      error = "--fov '" + v + "': expected the vertical field of view in degrees, 5 to 120";
    else
      (a == "--yaw" ? o.yaw : a == "--pitch" ? o.pitch : o.fov) = *d;
    return true;
  }
  if (a == "--ortho" || a == "--perspective") {
    const render::Projection p = a == "--ortho" ? render::Projection::Orthographic : render::Projection::Perspective;
    if (o.projection && *o.projection != p) error = "--ortho and --perspective: give one of them";
    o.projection = p;
    return true;
  }
  if (a == "--size") {
    std::string s = value().value_or("");
    auto size = parseImageSize(s);
    if (!size)
      error = "--size '" + s + "': expected WIDTHxHEIGHT, each 1.." + std::to_string(kMaxImageSide) +
              " pixels and at most " + std::to_string(kMaxImagePixels) + " in all, e.g. 1024x768";
    else
      o.size = size;
    return true;
  }
  if (a == "--smooth") {
    const std::string v = value().value_or("");
    if (v.size() != 1 || v[0] < '0' || v[0] > char('0' + kMaxSmoothLevels))
      error = "--smooth '" + v + "': expected the Catmull-Clark levels of the smooth view, 0 (the cage) to " +
              std::to_string(kMaxSmoothLevels);
    else
      o.smooth = v[0] - '0';
    return true;
  }
  if (a == "--no-ground") {
    o.ground = false;
    return true;
  }
  bool* flag = a == "--xray" ? &o.xray : a == "--wireframe" ? &o.wireframe : a == "--silhouette" ? &o.silhouette
             : a == "--lineart" ? &o.lineArt : a == "--transparent" ? &o.transparent
             : a == "--turnaround" ? &o.turnaround : nullptr;
  if (!flag) return false;
  *flag = true;
  return true;
}

std::string checkPictureOptions(const PictureOptions& o) {
  if (o.silhouette && o.lineArt) return "--silhouette and --lineart are two looks: give one of them";
  if ((o.silhouette || o.lineArt) && (o.xray || o.wireframe))
    return std::string(o.lineArt ? "--lineart" : "--silhouette") + " draws " +
           (o.lineArt ? "lines only" : "a flat shape") + ": --xray and --wireframe are for the clay view";
  if (o.fov && o.projection == render::Projection::Orthographic)
    return "--fov is the perspective's field of view: it does not go with --ortho";
  return {};
}

render::OrbitCamera pictureCamera(const PictureOptions& o) {
  render::OrbitCamera cam = render::namedViewCamera(o.view);
  if (o.yaw) cam.yawDegrees = *o.yaw;
  if (o.pitch) cam.pitchDegrees = *o.pitch;
  if (o.fov) cam.projection = render::Projection::Perspective;  // a field of view asks for perspective
  if (o.projection) cam.projection = *o.projection;
  if (o.fov) cam.fovYDegrees = *o.fov;
  return cam;
}

std::string documentTitle(const fs::path& input) {
  fs::path p = input;
  if (p.filename().empty()) p = p.parent_path();  // "dog/"
  std::string name = p.filename().string();
  for (const char* ext : {".beast.json", ".json"})
    if (name.size() > std::strlen(ext) && name.compare(name.size() - std::strlen(ext), std::string::npos, ext) == 0) {
      name.resize(name.size() - std::strlen(ext));
      break;
    }
  return name;
}

std::string describePicture(const PictureOptions& o) {
  if (o.turnaround) return "turnaround sheet";
  if (!o.yaw && !o.pitch && !o.fov && !o.projection) return std::string(render::namedViewName(o.view)) + " view";
  const render::OrbitCamera c = pictureCamera(o);
  auto deg = [](float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", double(v));
    return std::string(b);
  };
  return "yaw " + deg(c.yawDegrees) + ", pitch " + deg(c.pitchDegrees) + ", " +
         (c.projection == render::Projection::Orthographic ? "orthographic" : "perspective, fov " + deg(c.fovYDegrees)) +
         " view";
}

std::string inputFileProblem(const fs::path& file) {
  std::error_code ec;
  fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) return file.string() + ": no such file";
  if (fs::is_directory(st)) return file.string() + ": is a folder; expected a creature document";
  if (!fs::is_regular_file(st)) return file.string() + ": is not a regular file (a FIFO, socket or device); not read";
  return {};
}

void protectInputs(io::OutputSet& outputs, const fs::path& input, const std::vector<fs::path>& libraryDirs) {
  std::error_code ec;
  outputs.protect(input, fs::is_directory(input, ec) ? "in the animal folder being read" : "the creature document");
  for (const fs::path& d : libraryDirs) outputs.protect(d, "in the animal library folder");
}

std::string checkOutputs(const io::OutputSet& outputs, const std::vector<fs::path>& files) {
  for (const fs::path& f : files)
    if (std::string why = outputs.check(f); !why.empty()) return why;
  return {};
}

std::optional<std::pair<int, int>> parseImageSize(const std::string& s) {
  auto side = [](const std::string& t) -> std::optional<int> {
    if (t.empty() || t.size() > 5 || t.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    int v = std::stoi(t);
    if (v < 1 || v > kMaxImageSide) return std::nullopt;
    return v;
  };
  size_t x = s.find('x');
  if (x == std::string::npos) return std::nullopt;
  std::optional<int> w = side(s.substr(0, x)), h = side(s.substr(x + 1));
  if (!w || !h || long(*w) * long(*h) > kMaxImagePixels) return std::nullopt;
  return std::pair{*w, *h};
}

namespace {

// `list` with every skin mesh replaced by its limit surface after `levels` (kept in `smooth`), each
// item's quad range scaled with it (quad k's children are 4k..4k+3), and the cages kept for the
// wireframe.
render::DrawList smoothed(const render::DrawList& list, int levels, std::vector<std::unique_ptr<QuadMesh>>& smooth) {
  if (levels <= 0) return list;
  render::DrawList out = list;
  out.cages = list.skins;
  std::vector<std::pair<const QuadMesh*, const QuadMesh*>> made;
  const std::uint32_t scale = 1u << (2 * levels);
  for (render::SkinDrawItem& s : out.skins) {
    if (!s.mesh) continue;
    auto it = std::find_if(made.begin(), made.end(), [&](const auto& m) { return m.first == s.mesh; });
    if (it == made.end()) {
      smooth.push_back(std::make_unique<QuadMesh>(limitSurface(*s.mesh, levels)));
      made.push_back({s.mesh, smooth.back().get()});
      it = made.end() - 1;
    }
    const bool subdivided = it->second->quads.size() == std::size_t(scale) * s.mesh->quads.size();
    s.mesh = it->second;
    if (subdivided) {
      s.firstQuad *= scale;
      s.quadCount *= scale;
    }
  }
  return out;
}

}  // namespace

namespace {

// The turnaround sheet of `list` (framed on `points`), every cell in `cells`'s look.
std::string renderSheet(render::SceneRenderer& renderer, const render::DrawList& list,
                        const std::vector<glm::vec3>& points, const PictureOptions& o, const render::PictureSpec& cells,
                        Image& out) {
  io::FontFile font = io::loadLabelFont();
  if (!font.error.empty()) return "--turnaround: " + font.error;
  std::string error;
  std::unique_ptr<render::Typeface> typeface = render::Typeface::fromTtf(std::move(font.bytes), error);
  if (!typeface) return "--turnaround: " + font.path.string() + ": " + error;
  render::TurnaroundSpec spec;
  spec.cells = cells;
  spec.typeface = typeface.get();
  spec.title = o.title;
  PictureOptions fifth = o;
  fifth.turnaround = false;
  const std::string d = describePicture(fifth);  // "three-quarter view", "yaw -30, pitch 15, ... view"
  spec.fifthLabel = d.substr(0, d.size() - std::string(" view").size());
  if (o.size) std::tie(spec.width, spec.height) = *o.size;
  else spec.width = o.longSide;
  render::Sheet sheet;
  if (std::string e = render::renderTurnaround(renderer, list, points, spec, sheet); !e.empty()) return e;
  out.width = sheet.image.width;
  out.height = sheet.image.height;
  out.rgba = std::move(sheet.image.rgba);
  return {};
}

}  // namespace

std::string renderImageWith(render::SceneRenderer& renderer, const render::DrawList& given, const PictureOptions& o,
                            Image& out) {
  std::vector<std::unique_ptr<QuadMesh>> smooth;
  const render::DrawList list = smoothed(given, o.smooth, smooth);
  render::PictureSpec spec;
  spec.look = o.lineArt ? render::PictureLook::LineArt : o.silhouette ? render::PictureLook::Silhouette
                                                                      : render::PictureLook::Clay;
  spec.xray = o.xray;
  spec.wireframe = o.wireframe;
  spec.ground = o.ground;
  spec.transparent = o.transparent;
  spec.camera = pictureCamera(o);
  if (o.turnaround) return renderSheet(renderer, list, given.worldPoints(), o, spec, out);
  // Framed on the cage, so that a picture does not move with its smooth level.
  const std::vector<glm::vec3> points =
      render::pictureFramePoints(given.worldPoints(), o.ground && spec.look == render::PictureLook::Clay);
  const auto [w, h] =
      o.size ? *o.size : render::fittedPictureSize(spec.camera, points, o.longSide > 0 ? o.longSide : kPictureLongSide);
  spec.width = w;
  spec.height = h;
  render::framePicture(spec.camera, points, w, h);
  out.width = w;
  out.height = h;
  return render::renderPicture(renderer, list, spec, out.rgba);
}

std::string renderImage(const render::DrawList& list, const PictureOptions& o, Image& out) {
  render::HeadlessContextResult ctx = render::createHeadlessContext();
  if (!ctx.context) return ctx.error;
  // GL objects go before the context: everything below lives in this scope.
  render::SceneRendererResult renderer = render::SceneRenderer::create();
  if (!renderer.renderer) return renderer.error;
  return renderImageWith(*renderer.renderer, list, o, out);
}

}  // namespace bm::app
