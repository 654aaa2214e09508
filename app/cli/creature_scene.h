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
  int width = 1024, height = 768;
  bool xray = false, wireframe = false, silhouette = false, transparent = false;
  // Catmull-Clark levels of the smooth view (engine/skin/limit_surface.h), 0 = the cage. Two:
  // the silhouette no longer shows the cage's facets and a picture still draws in well under a
  // second.
  int smooth = 2;
};

// Pictures are for looking at: past these the offscreen target and the PNG take gigabytes and
// minutes (16384 x 16384 RGBA is 1 GiB of pixels before encoding).
inline constexpr int kMaxImageSide = 8192;
inline constexpr long kMaxImagePixels = 8192L * 4096L;  // 128 MiB of RGBA

// "WxH" with each side 1..kMaxImageSide and at most kMaxImagePixels in all; nullopt otherwise.
std::optional<std::pair<int, int>> parseImageSize(const std::string& s);

// The picture options render and assemble share: --view V, --size WxH, --smooth N, --xray,
// --wireframe, --silhouette, --transparent. If args[i] is one of them, applies it (consuming its value, so i
// may advance) and returns true; `error` is set when its value is wrong. Returns false for any
// other word.
bool parsePictureOption(const std::vector<std::string>& args, size_t& i, PictureOptions& o, std::string& error);

// Renders `list` headless (EGL), framed on its vertices, into `rgba` (width*height*4 bytes, top
// row first). Its skins are drawn as their limit surfaces after o.smooth levels; the wireframe
// shows their cages. Returns an empty string on success, otherwise one line saying what failed.
std::string renderImage(const render::DrawList& list, const PictureOptions& o, std::vector<std::uint8_t>& rgba);

// renderImage, then the PNG written atomically; nothing is written on failure.
std::string renderPicture(const render::DrawList& list, const PictureOptions& o, const std::filesystem::path& png);

}  // namespace bm::app
