// A turnaround sheet: the creature from the front, the side, the back and above, orthographic and
// all to one scale, and a fifth view (three-quarter unless the caller's camera says otherwise),
// each labelled, with the creature's true size and a scale bar, in one picture:
//
//   +---------+---------+---------+
//   |  FRONT  |  SIDE   |  BACK   |    one ground line across the row
//   +---------+---------+---------+
//   |  title  |   TOP   |  THREE- |    the top view under the side view, its length lined up
//   |  sizes  |         | QUARTER |
//   |  scale  |         |         |
//   +---------+---------+---------+
//
// The three columns are equally wide; the orthographic views take the scale that fits the
// creature's longest extent into a column. Every cell is a picture of render/picture.h in the
// sheet's look (clay, silhouette or line art).
//
// Contract: as renderPicture (a current GL context, the SceneRenderer made in it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/picture.h"
#include "render/text.h"

namespace bm::render {

// A sheet's width when the caller gives no size: three cells of 800 pixels.
inline constexpr int kSheetWidth = 2400;
// A sheet made to its layout is at most this tall (a very tall, thin creature gets a smaller
// scale instead of a picture of gigabytes).
inline constexpr int kMaxSheetHeight = 8192;

struct TurnaroundSpec {
  // The look of every cell (look, x-ray, wireframe, ground, transparency, colours); its camera's
  // direction and projection are the fifth view's.
  PictureSpec cells;
  std::string fifthLabel = "three-quarter";
  // Both given: the sheet's size. Only the width: that wide, as tall as the layout needs.
  // Neither: kSheetWidth wide.
  int width = 0, height = 0;
  std::string title;          // the creature's name, at the top of the info cell
  const Typeface* typeface = nullptr;  // required: the labels
};

struct Sheet {
  Canvas image;
  float pixelsPerMetre = 0;  // of the orthographic views
  float scaleBarMetres = 0;  // the length the scale bar shows
  // Where the scale bar's ends are in the image, pixels (for tests and a person checking it).
  float scaleBarX0 = 0, scaleBarX1 = 0, scaleBarY = 0;
};

// A scale bar's length for about `aboutMetres`: 1, 2 or 5 times a power of ten, at most that.
float niceLength(float aboutMetres);
// "50 cm", "2 m", "5 mm": a length as a scale bar labels it.
std::string lengthLabel(float metres);

// Draws the sheet of `list`; `points` are what each view frames (the creature's cage). Returns ""
// or one line saying what failed.
std::string renderTurnaround(SceneRenderer& renderer, const DrawList& list, const std::vector<glm::vec3>& points,
                             const TurnaroundSpec& spec, Sheet& out);

}  // namespace bm::render
