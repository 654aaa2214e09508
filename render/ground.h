// The ground a picture's creature stands on: a soft contact shadow and a ground line.
//
// The ground is the plane y = the creature's lowest point. The shadow is made from a height map,
// the creature seen from straight below (orthographic, one depth pass): how high the lowest
// surface is above each patch of ground. Where a surface nearly touches the ground (feet) the
// shadow is dark and tight; under the body it is faint and wide, so the creature reads as
// standing, not floating. It is drawn on the ground plane under everything else.
// The ground line is a thin band on the ground plane's level, across the view through the middle
// of the creature's footprint: in a side or front view it is the line the feet stand on.
//
// Contract: like SceneRenderer, needs a current GL 3.3 core context, the same one for the
// pass's lifetime. shadowFromHeights and the footprint are pure CPU.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/mesh.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace bm::render {

// Shadow shape, as fractions of the creature's size (the mean of its height and its footprint's
// longer side): a surface casts a contact shadow when it is within kContactReach of the ground,
// blurred by kContactBlur; the whole body casts a faint wide one, blurred by kBodyBlur.
inline constexpr float kContactReach = 0.2f;   // a paw and the lower leg of a quadruped
inline constexpr float kContactBlur = 0.02f;   // soft, yet showing around a paw
inline constexpr float kBodyBlur = 0.07f;      // wide enough to read as light from a cloudy sky
inline constexpr int kShadowTexels = 256;      // texels on the longer side of the shadow map

struct ContactShadow {
  int width = 0, height = 0;    // texels
  std::vector<float> darkness;  // 0 (none) to 1, row 0 at minZ, column 0 at minX
  float minX = 0, maxX = 0, minZ = 0, maxZ = 0, groundY = 0;  // the ground patch it covers
};

// The patch of ground a creature with bounds `creature` may shadow at all: its footprint grown
// by the reach of the widest blur (the shadow map covers it).
Aabb shadowFootprint(const Aabb& creature);
// The patch where the shadow of a creature with these vertices visibly darkens the ground: under
// its lower half, grown by the blurs' visible reach. Its corners frame a picture's ground.
Aabb visibleShadowPatch(const std::vector<glm::vec3>& points);

// The shadow from a height map of `width` x `height` texels of `texel` metres: heights[i] is how
// far above the ground the lowest surface over texel i is (+infinity: none), row 0 at minZ.
// `size` is the creature's size that the blurs and reach are fractions of. Pure CPU.
std::vector<float> shadowFromHeights(const std::vector<float>& heights, int width, int height, float texel,
                                     float size);

// Renders the height map of `list` with `renderer` into an offscreen target of its own and makes
// the shadow. Leaves the default framebuffer bound. Returns "" or what failed.
std::string makeContactShadow(SceneRenderer& renderer, const DrawList& list, ContactShadow& out);

class GroundPass;
struct GroundPassResult {
  std::unique_ptr<GroundPass> pass;
  std::string error;
};

class GroundPass {
 public:
  static GroundPassResult create();
  ~GroundPass();
  GroundPass(const GroundPass&) = delete;
  GroundPass& operator=(const GroundPass&) = delete;

  // Darkens the bound framebuffer's `viewport` by the shadow (colour `shade`, at most `opacity`),
  // blended premultiplied over what is there, neither depth-tested nor writing depth: draw it
  // first, on the cleared background.
  void drawShadow(const ContactShadow& shadow, const OrbitCamera& camera, const Viewport& viewport,
                  const glm::vec3& shade, float opacity);
  // The ground line at y = groundY through `centre` (its x and z), across the view, `pixels` wide
  // (in the viewport's pixels), depth-tested against what is drawn and not writing depth.
  // `colour` is premultiplied and written without blending, so its alpha can mark the line's
  // pixels (the line-art pass does). Not drawn when the view looks more than
  // kGroundLineMaxPitch up or down.
  void drawLine(float groundY, const glm::vec3& centre, const OrbitCamera& camera, const Viewport& viewport,
                float pixels, const glm::vec4& colour);

 private:
  GroundPass() = default;
  void draw(const std::vector<float>& vertices, const OrbitCamera& camera, const Viewport& viewport, int mode,
            const glm::vec4& colour);
  unsigned program_ = 0, vao_ = 0, buffer_ = 0, texture_ = 0;
  int uViewProjection_ = -1, uMode_ = -1, uColour_ = -1, uShadow_ = -1;
};

// Views steeper than this draw no ground line: it is the ground seen edge-on, as in a side,
// front or back view; from above the shadow shows the ground (a line would cut across it).
inline constexpr float kGroundLineMaxPitch = 5.0f;

}  // namespace bm::render
