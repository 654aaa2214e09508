// What `render` and `assemble` share: a creature document loaded with its library and evaluated
// (connections applied), the evaluated state as a draw list, and a headless picture of a draw
// list written to a PNG. Every failure is one line naming the file and the entry.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/creature/evaluate.h"
#include "engine/skin/merge.h"
#include "engine/skin/skin_stage.h"
#include "io/atomic_file.h"
#include "io/document_io.h"
#include "io/library.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace bm::app {

struct LoadedCreature {
  io::LoadedDocument document;
  MergedSurface welded;  // the evaluated skin welded at its seams, for pictures (see creatureDrawList)
  std::unique_ptr<io::LoadedLibrary> library;  // owns the assets the state points into
  std::unique_ptr<Library> subdivided;         // with --subdivide: the library the state points into
  Evaluation evaluation;                       // evaluation.state is set when loading succeeded
  std::vector<std::filesystem::path> libraryDirs;  // every library folder loaded (inputs: never written)
  std::vector<std::string> warnings;               // e.g. a BEASTMASTER_LIBRARY folder that does not exist
};

// Why `file` cannot be read as a command's input, as one line ("F: no such file", "F: is not a
// regular file (a FIFO ...)"); empty when it can.
std::string inputFileProblem(const std::filesystem::path& file);

// Marks the command's inputs in `outputs`: `input` (the document or animal folder) and every
// folder of `libraryDirs`, so that no output replaces any file under them.
void protectInputs(io::OutputSet& outputs, const std::filesystem::path& input,
                   const std::vector<std::filesystem::path>& libraryDirs);

// The first of `files` that `outputs` refuses to write, as one line; empty when all can be.
std::string checkOutputs(const io::OutputSet& outputs, const std::vector<std::filesystem::path>& files);

// Loads `file`, the library from its "library" entries followed by defaultLibraryDirs(), and
// evaluates it: bones, then `skin` as the skin stage of each connection (default: the engine's,
// engine/skin/skin_stage.h; null leaves skins as placed). Only the animals
// the document uses must load without errors. A document "library" folder that does not exist
// is an error; a default one (BEASTMASTER_LIBRARY) that does not exist is a warning. Returns an empty string on success, otherwise one
// line: "file: field: message" for the document, or the animal file's problem.
// `subdivide` > 0 Catmull-Clark subdivides every part's skin that many times before assembly
// (engine/skin/subdivide.h).
std::string loadCreature(const std::filesystem::path& file, LoadedCreature& out, SkinStage skin = skinStage,
                         int subdivide = 0);

// Every placed part's skin and bones, already in creature space (identity transforms). Points
// into `state`, which must outlive the list. With `welded` (the skin welded at its seams,
// engine/skin/creature_surface.h) that one mesh is drawn instead of the parts' skins, so shading
// runs smoothly across the seams instead of showing each part's edge.
render::DrawList creatureDrawList(const CreatureState& state, const QuadMesh* welded = nullptr);

struct PictureOptions {
  render::NamedView view = render::NamedView::ThreeQuarter;
  // --yaw, --pitch, --fov (degrees) and --ortho / --perspective: the named view's unless given.
  std::optional<float> yaw, pitch, fov;
  std::optional<render::Projection> projection;
  // --size; unset: `longSide` pixels on the longer side (0: kPictureLongSide), the other fitted
  // to the creature; a turnaround sheet `longSide` (0: render::kSheetWidth) wide.
  std::optional<std::pair<int, int>> size;
  int longSide = 0;
  bool xray = false, wireframe = false, silhouette = false, lineArt = false, transparent = false;
  bool ground = true;       // --no-ground: no contact shadow or ground line
  bool turnaround = false;  // --turnaround: front, side, back, top and this view on one sheet
  // Catmull-Clark levels of the smooth view (engine/skin/limit_surface.h), 0 = the cage. Two:
  // the silhouette no longer shows the cage's facets and a picture still draws in well under a
  // second.
  int smooth = 2;
  std::string title;  // a turnaround sheet's heading: the document's or animal's name
};

// A picture's longer side when --size is not given: a page's width on screen, enough to draw
// over at full size.
inline constexpr int kPictureLongSide = 1024;

// Pictures are for looking at: past these the offscreen target and the PNG take gigabytes and
// minutes (16384 x 16384 RGBA is 1 GiB of pixels before encoding).
inline constexpr int kMaxImageSide = 8192;
inline constexpr long kMaxImagePixels = 8192L * 4096L;  // 128 MiB of RGBA

// "WxH" with each side 1..kMaxImageSide and at most kMaxImagePixels in all; nullopt otherwise.
std::optional<std::pair<int, int>> parseImageSize(const std::string& s);

// The picture options render and assemble share: --view V, --yaw DEG, --pitch DEG, --fov DEG,
// --ortho, --perspective, --size WxH, --smooth N, --xray, --wireframe, --silhouette, --lineart,
// --transparent, --no-ground, --turnaround. If args[i] is one of them, applies it (consuming its
// value, so i may advance) and returns true; `error` is set when its value is wrong. Returns
// false for any other word.
bool parsePictureOption(const std::vector<std::string>& args, size_t& i, PictureOptions& o, std::string& error);

// Options that contradict each other (--silhouette with --lineart, --fov with --ortho, ...), as
// one line; empty when they go together.
std::string checkPictureOptions(const PictureOptions& o);

// The camera the options ask for: the named view with --yaw, --pitch, --fov and the projection
// applied (framing comes when the picture is drawn).
render::OrbitCamera pictureCamera(const PictureOptions& o);

// A sheet's heading for an input: "griffin" for griffin.beast.json, "dog" for an animal folder.
std::string documentTitle(const std::filesystem::path& input);

// "three-quarter view" or "yaw -30, pitch 15, perspective view"; "turnaround sheet" for a sheet.
std::string describePicture(const PictureOptions& o);

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4, top row first, straight alpha
};

// Draws `list` as the options say with `renderer`, in the current GL context: framed on its
// vertices with a margin (render/picture.h), its skins as their limit surfaces after o.smooth
// levels (the wireframe shows their cages), or a turnaround sheet (render/turnaround.h).
// Returns an empty string on success, otherwise one line saying what failed.
std::string renderImageWith(render::SceneRenderer& renderer, const render::DrawList& list, const PictureOptions& o,
                            Image& out);

// renderImageWith in a headless (EGL) context of its own.
std::string renderImage(const render::DrawList& list, const PictureOptions& o, Image& out);

}  // namespace bm::app
