// Pictures to draw over: one view of a draw list, drawn offscreen at a multiple of its size and
// filtered down, so every edge is anti-aliased, in one of three looks:
//   clay        the scene renderer's clay (optionally x-ray and wireframe) in a mid tone on light
//               paper, every lit tone at least 3:1 against the paper, standing on a soft contact
//               shadow with a ground line (render/ground.h);
//   silhouette  one dark flat shape on the paper;
//   line art    black outline, contour and crease lines on white (render/line_art.h), with the
//               ground line.
// framePicture and fittedPictureSize place the creature with a margin on every side, so it
// fills the frame.
//
// Contract: renderPicture needs a current GL 3.3 core context and the SceneRenderer made in it;
// it makes (and frees) its own offscreen targets and leaves the default framebuffer bound.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/camera.h"
#include "render/scene_renderer.h"

namespace bm::render {

enum class PictureLook { Clay, Silhouette, LineArt };

// The free border around the creature, as a fraction of the picture's side: room for a pencil
// line beyond the silhouette without the creature looking lost in its frame.
inline constexpr float kPictureMargin = 0.06f;

struct PictureSpec {
  int width = 1024, height = 768;
  OrbitCamera camera;  // used as it is: frame it first (framePicture)
  PictureLook look = PictureLook::Clay;
  bool xray = false, wireframe = false;  // clay only
  bool ground = true;  // clay: contact shadow and ground line; line art: the ground line
  bool transparent = false;  // the paper is alpha 0 (a shadow stays, half transparent)
  // sRGB. Paper a light warm white; clay a mid warm grey whose brightest lit tone keeps 3:1
  // against the paper (tests/render measure it) and whose shadows still show form.
  glm::vec3 paper{0.96f, 0.955f, 0.94f};
  glm::vec3 clay{0.80f, 0.76f, 0.71f};
  glm::vec2 clayTone{0.27f, 0.58f};  // RenderOptions::tone: shadows light enough to draw on
  float clayToneContrast = 1.8f;     // the lit side's tones spread over the band
  glm::vec3 ink{0.04f, 0.04f, 0.05f};  // silhouette, lines
};

// The colour behind the creature: white for line art (black lines on white), else the paper.
glm::vec3 pictureBackground(const PictureSpec& spec);

// What a picture frames: `points` (the creature) and, with `shadow` (the clay look's ground), the
// corners of the patch its contact shadow visibly darkens (render/ground.h).
std::vector<glm::vec3> pictureFramePoints(std::vector<glm::vec3> points, bool shadow);

// framePoints (render/camera.h) for a width x height picture with `margin` on every side.
void framePicture(OrbitCamera& cam, const std::vector<glm::vec3>& points, int width, int height,
                  float margin = kPictureMargin);

// The size whose longer side is `longSide` and whose other side makes `points`, seen from
// `cam`'s direction and projection and framed with `margin`, touch the margin on all four sides
// (that side at least a quarter of the longer one).
std::pair<int, int> fittedPictureSize(const OrbitCamera& cam, const std::vector<glm::vec3>& points, int longSide,
                                      float margin = kPictureMargin);

// Draws `list` as `spec` says into `rgba` (width*height*4 bytes, top row first, straight alpha).
// The ground is the lowest point of `list`. Returns "" or one line saying what failed.
std::string renderPicture(SceneRenderer& renderer, const DrawList& list, const PictureSpec& spec,
                          std::vector<std::uint8_t>& rgba);

}  // namespace bm::render
