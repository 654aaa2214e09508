// Draws engine meshes with OpenGL 3.3 core into whatever framebuffer is bound: a window's (the
// editor passes its current context) or an OffscreenTarget (headless pictures).
//
// Looks (RenderOptions):
//   clay        soft view-lit clay for skin (light warm grey, times each item's tint), so form
//               and silhouette read at a glance; bones ivory. Normals split at creases sharper
//               than 60 degrees. A depth cue darkens and cools surfaces from the nearest
//               to the farthest point of what is drawn (its meshes' boxes), so overlapping parts
//               facing the same way stay apart.
//   xray        skin drawn semi-transparent, clearest where it faces the viewer (one layer: a
//               depth pre-pass keeps only the nearest surface), then bones on top, depth-tested
//               only against each other.
//   wireframe   the QuadMesh's quad edges over the skin (never the triangle diagonals).
//   silhouette  every item in one flat dark colour on the background; edges anti-aliased by the
//               target's multisampling (blends of the two colours, only along the outline).
//   normals     every surface's view-space normal as its colour (n * 0.5 + 0.5, alpha 1), no
//               blending or multisampling: the input of the line-art pass (render/line_art.h).
//   grid        a ground grid on the plane y = grid.height.
// The background may be transparent (alpha 0); colours are blended premultiplied, so read the
// target back with unpremultiply (OffscreenTarget::readRgba does by default).
//
// Contract: create() and every call need a current GL 3.3 core context, the same one for the
// renderer's lifetime; destroy it with that context current. Meshes are uploaded once and
// re-uploaded only when they change (render/gpu_mesh_cache.h). render() restores the GL state it
// changes (capabilities, masks, depth and blend functions, viewport, program, vertex array),
// except the clear colour and polygon offset values, and never changes the framebuffer binding.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/mesh.h"
#include "render/camera.h"
#include "render/gpu_mesh_cache.h"

namespace bm::render {

// The meshes are borrowed for the call only; they must outlive render().
struct SkinDrawItem {
  const QuadMesh* mesh = nullptr;
  glm::mat4 transform{1.0f};  // mesh space -> world space (placement)
  glm::vec3 tint{1.0f};       // multiplies the clay colour: selection and hover colours
  // Only quads [firstQuad, firstQuad + quadCount) of the mesh (0: all): one part's group of a
  // welded skin, tinted on its own while the normals still run smoothly across the seams. Several
  // items may share a mesh; its wireframe is drawn once.
  std::uint32_t firstQuad = 0, quadCount = 0;
};

struct BoneDrawItem {
  const TriMesh* mesh = nullptr;
  glm::mat4 transform{1.0f};
  glm::vec3 tint{1.0f};
};

struct DrawList {
  std::vector<SkinDrawItem> skins;
  std::vector<BoneDrawItem> bones;
  // The quad cages of skins drawn smooth (engine/skin/limit_surface.h): the wireframe draws
  // these edges instead of the drawn skins', so it shows the mesh an artist exports.
  std::vector<SkinDrawItem> cages;
  std::vector<glm::vec3> worldPoints() const;  // every vertex through its transform; O(vertices)
  Aabb worldBounds() const;                     // their box; O(vertices)
};

struct GridOptions {
  bool show = false;
  float height = 0;     // y of the ground plane, metres
  float halfExtent = 2; // metres
  float spacing = 0.1f; // metres between lines
};

struct RenderOptions {
  bool xray = false;
  bool wireframe = false;
  bool silhouette = false;
  bool normals = false;  // wins over every other look
  bool depthCue = true;
  bool showBones = true;  // outside x-ray, bones are depth-tested with the skin (hidden inside it)
  GridOptions grid;
  glm::vec4 background{0.93f, 0.93f, 0.94f, 1.0f};  // straight alpha; alpha 0: transparent
  glm::vec3 clayColour{0.80f, 0.76f, 0.71f};
  glm::vec3 boneColour{0.93f, 0.90f, 0.83f};         // ivory
  glm::vec3 wireColour{0.22f, 0.22f, 0.25f};
  glm::vec3 silhouetteColour{0.12f, 0.12f, 0.14f};
  float xraySkinAlpha = 0.35f;  // faces the viewer at about half this, grazing edges opaque
  // The lit tones (sRGB, 0 black to 1 white) squeezed into [tone.x, tone.y]: the whole range in
  // the viewport; a mid-tone band in pictures on light paper (render/picture.h).
  glm::vec2 tone{0.0f, 1.0f};
  float toneContrast = 1.0f;  // > 1 spreads the light tones before squeezing (t^contrast)
  bool clear = true;  // false: draw over what the framebuffer holds (e.g. a panel background)
};

struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;  // GL window coordinates: (x, y) is the bottom-left
};

struct RenderStats {
  int skinsDrawn = 0;
  int bonesDrawn = 0;
  int trianglesDrawn = 0;
  int meshUploads = 0;  // meshes (re)uploaded during this call
  std::string glError;  // empty when OpenGL reported no error
};

class SceneRenderer;
struct SceneRendererResult {
  std::unique_ptr<SceneRenderer> renderer;
  std::string error;  // shader compile or link log, when renderer is null
};

class SceneRenderer {
 public:
  static SceneRendererResult create();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws into the bound framebuffer's `viewport` (cleared there first when options.clear).
  // Items with a null mesh are skipped. Cost: O(changed meshes) uploads plus the draw calls.
  RenderStats render(const DrawList& list, const OrbitCamera& camera, const Viewport& viewport,
                     const RenderOptions& options);

  GpuMeshCache& meshCache() { return cache_; }

 private:
  SceneRenderer() = default;
  struct Uniforms {
    int modelView = -1, projection = -1, normalMatrix = -1, colour = -1, alpha = -1, mode = -1,
        ortho = -1, depthRange = -1, tone = -1;
  };
  void drawGrid(const GridOptions& g, const glm::mat4& view, const glm::vec3& colour);
  unsigned program_ = 0;
  Uniforms u_;
  unsigned gridVao_ = 0, gridBuffer_ = 0;
  GpuMeshCache cache_;
};

}  // namespace bm::render
