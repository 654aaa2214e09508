// A headless OpenGL 3.3 core context through EGL surfaceless (Mesa llvmpipe or a GPU driver):
// no display, no window, no surface. Draw into an OffscreenTarget (render/offscreen.h).
//
// Contract: createHeadlessContext() either returns a context that is current on the calling
// thread, or no context and an error saying which EGL step failed and why. It never prints and
// never throws. Destroying the context releases it from the thread. Several contexts may exist
// at once; the EGL display is terminated when the last one is destroyed.
#pragma once

#include <memory>
#include <string>

namespace bm::render {

struct HeadlessContextResult;
HeadlessContextResult createHeadlessContext();

class HeadlessContext {
 public:
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Makes this context current on the calling thread again (after another context was used).
  bool makeCurrent();
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }
  // How the display was obtained: "EGL_PLATFORM_SURFACELESS_MESA" or "default display".
  const std::string& platform() const { return platform_; }

 private:
  friend HeadlessContextResult createHeadlessContext();
  HeadlessContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
  std::string platform_;
};

struct HeadlessContextResult {
  std::unique_ptr<HeadlessContext> context;  // null on failure
  std::string error;                         // why, when context is null
};

// Tries eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA), then the default display with
// EGL_PLATFORM=surfaceless (set only when the variable is unset), and asks for a 3.3 core context.
HeadlessContextResult createHeadlessContext();

}  // namespace bm::render
