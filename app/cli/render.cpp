// beastmaster render PATH --png OUT.png [--view side|front|back|top|three-quarter] [--yaw DEG]
//                        [--pitch DEG] [--fov DEG] [--ortho|--perspective] [--size WxH] [--smooth 0-3]
//                        [--xray] [--wireframe] [--silhouette] [--lineart] [--transparent]
//                        [--no-ground] [--turnaround] [--pose rest|NAME[,NAME...]]
//
// PATH is an animal folder (every part in its default placement, i.e. the animal's own space) or
// a creature document, evaluated: parts placed, then the connections applied in order
// (app/cli/creature_scene.h, shared with `assemble`). Renders headless through EGL and writes the
// PNG atomically: on any error it prints one line to stderr, exits non-zero and leaves no PNG
// behind. The PNG may not replace what is read: the document, the animal folder or any file in
// a loaded library folder.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/creature_scene.h"
#include "app/cli/pose_option.h"
#include "engine/skin/creature_surface.h"
#include "io/library.h"
#include "io/png.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

struct RenderRequest {
  fs::path input;
  fs::path png;
  PictureOptions picture;
  PoseChoice pose;
  bool poseGiven = false;
};

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "beastmaster render: %s\n", message.c_str());
  return code;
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
    } else if (std::string err; parsePictureOption(args, i, r.picture, err)) {
      if (!err.empty()) return err;
    } else if (parsePoseOption(args, i, r.pose, err)) {
      if (!err.empty()) return err;
      r.poseGiven = true;
    } else if (a.rfind("--", 0) == 0) {
      return "unknown option '" + a + "' (see 'beastmaster render --help')";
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
  return checkPictureOptions(r.picture);
}

// What gets drawn for an animal folder: its parts (kept alive here) in their own space, the
// skin welded where the parts' borders meet so the animal reads as one surface.
struct AnimalScene {
  io::LoadedAnimal animal;
  MergedSurface welded;
  render::DrawList list;
};

std::string loadAnimalScene(const fs::path& dir, AnimalScene& scene) {
  scene.animal = io::loadAnimal(dir);
  const io::Problem* first = nullptr;
  int errors = 0;
  for (const io::Problem& p : scene.animal.problems)
    if (p.severity == io::Problem::Severity::Error && errors++ == 0) first = &p;
  if (first)
    return first->str() + (errors > 1 ? " (and " + std::to_string(errors - 1) + " more; run 'beastmaster validate " +
                                            dir.string() + "')"
                                      : "");
  if (scene.animal.animal.parts.empty()) return dir.string() + ": the animal has no parts to draw";
  scene.welded = mergeAnimal(scene.animal.animal);
  if (scene.welded.ok()) scene.list.skins.push_back({&scene.welded.mesh, glm::mat4(1.0f)});
  for (const auto& part : scene.animal.animal.parts) {
    if (!scene.welded.ok()) scene.list.skins.push_back({&part->skin, glm::mat4(1.0f)});
    for (const Bone& b : part->bones) scene.list.bones.push_back({&b.mesh, glm::mat4(1.0f)});
  }
  return {};
}

}  // namespace

const char* kUsage =
    "usage: beastmaster render PATH --png OUT.png [--view side|front|back|top|three-quarter]\n"
    "                          [--yaw DEG] [--pitch DEG] [--fov DEG] [--ortho|--perspective]\n"
    "                          [--size WxH] [--smooth 0-3] [--xray] [--wireframe] [--silhouette]\n"
    "                          [--lineart] [--transparent] [--no-ground] [--turnaround]\n"
    "                          [--pose rest|NAME[,NAME...]]\n"
    "Renders an animal folder (its parts as they sit) or a creature document (evaluated as\n"
    "'assemble' does) headless into a PNG to draw over: clay on light paper, standing on a soft\n"
    "contact shadow and a ground line (--no-ground: neither), framed with a margin.\n"
    "--view picks a named view (default three-quarter); --yaw and --pitch (degrees: yaw 0 faces the\n"
    "creature, -90 its right side; pitch 90 looks straight down) turn it, --fov sets the perspective's\n"
    "vertical field of view, --ortho and --perspective the projection. --size defaults to 1024\n"
    "pixels on the longer side, the other fitted to the creature. --smooth N draws the skin's\n"
    "Catmull-Clark limit surface after N levels (default 2; 0: the quad cage as it is). --xray shows\n"
    "the bones through the skin, --wireframe the cage's quads over it, --silhouette a black shape\n"
    "on white, --lineart black outlines, contours and creases on white, --transparent an alpha\n"
    "background. --turnaround draws one sheet: front, side, back and top to one scale with a scale\n"
    "bar, and the view the camera options choose (default three-quarter), each labelled.\n"
    "A document is drawn in the pose it was saved with; --pose rest draws its rest pose, --pose walk\n"
    "(or run, rear-up, wings-spread, wings-folded; several comma-separated, applied in order) puts\n"
    "one-click poses over the saved one, when the creature has the legs or wings they move.";

int runRender(const Words& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::puts(kUsage);
      return 0;
    }
  RenderRequest req;
  if (std::string e = parseArgs(args, req); !e.empty()) return fail(e, 2);

  std::error_code ec;
  AnimalScene animal;
  LoadedCreature creature;  // owns what a document's draw list points into
  PosedScene posed;
  render::DrawList list;
  size_t parts = 0;
  const bool folder = fs::is_directory(req.input, ec);
  if (!folder && !fs::exists(fs::status(req.input, ec))) return fail(req.input.string() + ": no such file or folder");
  if (!folder)
    if (std::string e = inputFileProblem(req.input); !e.empty()) return fail(e);
  // The PNG may replace none of what is read: checked before the work and once the library is known.
  io::OutputSet outputs;
  protectInputs(outputs, req.input, {});
  if (std::string e = checkOutputs(outputs, {req.png}); !e.empty()) return fail(e);
  if (folder && req.poseGiven && !req.pose.rest)
    return fail("--pose " + posePresetList(req.pose.presets) + ": an animal folder has no rig to pose; give a creature document", 2);
  if (folder) {
    if (std::string e = loadAnimalScene(req.input, animal); !e.empty()) return fail(e);
    list = animal.list;
    parts = animal.animal.animal.parts.size();
  } else {
    if (req.input.extension() != ".json")
      return fail(req.input.string() + ": expected an animal folder or a creature document (*.json)");
    if (std::string e = loadCreature(req.input, creature); !e.empty()) return fail(e);
    for (const std::string& w : creature.warnings) std::fprintf(stderr, "beastmaster render: warning: %s\n", w.c_str());
    protectInputs(outputs, req.input, creature.libraryDirs);
    if (std::string e = checkOutputs(outputs, {req.png}); !e.empty()) return fail(e);
    if (std::string e = poseScene(creature, req.input, req.pose, posed); !e.empty()) return fail(e);
    list = creatureDrawList(*posed.state, posed.welded.ok() ? &posed.welded.mesh : nullptr);
    parts = creature.document.document.parts.size();
  }
  Image image;
  std::string bytes, error;
  if (req.picture.title.empty()) req.picture.title = documentTitle(req.input);
  if (std::string e = renderImage(list, req.picture, image); !e.empty()) return fail(e);
  if (!io::encodePng(image.width, image.height, image.rgba, bytes, error)) return fail(req.png.string() + ": " + error);
  outputs.add(req.png, std::move(bytes));
  if (io::WriteResult w = outputs.commit(); !w) return fail(w.error);
  std::printf("wrote %s (%dx%d, %s, %zu parts)\n", req.png.string().c_str(), image.width, image.height,
              describePicture(req.picture).c_str(), parts);
  return 0;
}

}  // namespace bm::app
