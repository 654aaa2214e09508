// Line art from a surface buffer: the lines an artist draws over, found where the picture's
// depth and normals jump. Pure CPU, no GL: render/picture.cpp fills the buffer from a normals
// render (render/scene_renderer.h) and the depth buffer.
//
// Three kinds of line, each as wide as its LineArtStyle entry:
//   outline   where the creature meets the background: the silhouette, the heaviest line;
//   contour   where a nearer surface passes in front of a farther one (a leg over the belly, a
//             wing over the back): depth jumps by more than a surface at kContourSlope could
//             and by twice the steps beside it (a surface at a grazing angle steps evenly);
//   crease    where the surface folds sharply (normals more than creaseDegrees apart, with a
//             surface on each side at least two pixels wide: no speckle where sheets touch).
// Each line is drawn on the nearer side of its edge, as a round-ended stroke, so it hugs the
// shape that makes it.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace bm::render {

struct SurfaceBuffer {
  int width = 0, height = 0;
  // Per pixel, top row first. kind: 0 background, 1 surface, 2 ground line (ink as it is).
  std::vector<std::uint8_t> kind;
  std::vector<glm::vec3> normal;  // view space, unit, where kind is 1
  std::vector<float> depth;       // metres from the eye along the view, where kind is 1
  // The size of one pixel: at one metre from the eye (perspective), or everywhere (orthographic).
  float pixelAtOneMetre = 0;
  float orthoPixel = 0;  // > 0: orthographic
  float pixelAt(float depth) const { return orthoPixel > 0 ? orthoPixel : pixelAtOneMetre * depth; }
};

struct LineArtStyle {
  // Line widths in the buffer's pixels.
  float outline = 3.0f, contour = 2.0f, crease = 1.5f;
  float creaseDegrees = 55.0f;  // sharper than a shoulder's turn, as sharp as a fold
};

// A surface rising this steeply away from the eye (depth per pixel of width: about 84 degrees
// from facing it) is a surface, not a jump: steeper steps between neighbours are contours.
inline constexpr float kContourSlope = 10.0f;

// The ink of every pixel, 0 (paper) to 1 (black), width*height values.
std::vector<float> lineArtInk(const SurfaceBuffer& buffer, const LineArtStyle& style);

}  // namespace bm::render
