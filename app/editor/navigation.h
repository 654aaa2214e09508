// Viewport navigation: turns mouse and key input into orbit-camera changes, in the two styles
// artists know. Pure math on render::OrbitCamera, so it is tested without a window.
//
//   Maya:    Alt + left drag orbit, Alt + middle drag pan, Alt + right drag dolly, wheel zoom.
//   Blender: middle drag orbit, Shift + middle drag pan, Ctrl + middle drag dolly, wheel zoom.
// Both: F frames the selection (or everything), 1 / 3 / 7 front / side / top, 5 toggles
// perspective and orthographic.
#pragma once

#include <glm/vec2.hpp>

#include "render/camera.h"

namespace bm::app {

enum class NavigationStyle { Maya, Blender };

enum class DragKind { None, Orbit, Pan, Dolly };

struct MouseButtons {
  bool left = false, middle = false, right = false;
};
struct Modifiers {
  bool alt = false, shift = false, ctrl = false;
};

// Which drag a button/modifier combination starts in the given style.
DragKind dragKindFor(NavigationStyle style, const MouseButtons& b, const Modifiers& m);

// Applies a mouse movement of `deltaPixels` (x right, y down) in a viewport `viewportHeight`
// pixels tall. Orbit: 0.3 degrees per pixel, pitch clamped to +-89.5. Pan: moves the target so the
// point under the cursor stays under it. Dolly: exponential in distance (and ortho height).
void applyDrag(render::OrbitCamera& cam, DragKind kind, glm::vec2 deltaPixels, int viewportHeight);

// Wheel: positive steps zoom in, 10% per step, never closer than 1 mm.
void applyWheel(render::OrbitCamera& cam, float steps);

}  // namespace bm::app
