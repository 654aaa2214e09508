// An offscreen render target: RGBA8 colour + 24-bit depth, multisampled when the driver allows
// (resolved on read). Works in any current GL 3.3 core context: headless EGL or a window's.
//
// Contract: create() needs a current context and returns a target or an error (size out of
// range, framebuffer incomplete). The target's GL objects belong to that context: destroy it
// with the same context current. readRgba() resolves and returns width*height*4 bytes, top row
// first (the order PNG writers expect), and leaves the default framebuffer bound.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bm::render {

struct OffscreenResult;
struct OffscreenOptions;
OffscreenResult createOffscreen(const OffscreenOptions& options);

struct OffscreenOptions {
  int width = 1024;
  int height = 768;
  int samples = 4;  // clamped to GL_MAX_SAMPLES; 1 or 0 means no multisampling
};

class OffscreenTarget {
 public:
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // what the driver gave: 1 when not multisampled

  // Binds the target for drawing and sets the viewport to cover it.
  void bind();
  // The rendered picture. `unpremultiply`: the renderer blends premultiplied colour, which is
  // what a transparent background needs undone before writing straight-alpha PNG.
  std::vector<std::uint8_t> readRgba(bool unpremultiply = true);
  // The depth buffer as window depths, 0 at the near plane to 1 at the far one (and where
  // nothing was drawn), width*height floats, top row first. Only a single-sampled target's
  // depth can be read: empty when samples() > 1. Leaves the default framebuffer bound.
  std::vector<float> readDepth();

 private:
  friend OffscreenResult createOffscreen(const OffscreenOptions& options);
  OffscreenTarget() = default;
  int width_ = 0, height_ = 0, samples_ = 1;
  unsigned drawFbo_ = 0, drawColour_ = 0, drawDepth_ = 0;  // multisampled (or the only) target
  unsigned resolveFbo_ = 0, resolveColour_ = 0;            // single-sampled copy, when samples > 1
};

struct OffscreenResult {
  std::unique_ptr<OffscreenTarget> target;
  std::string error;
};

// Sizes must be 1..GL_MAX_RENDERBUFFER_SIZE (at least 16384 on llvmpipe).
OffscreenResult createOffscreen(const OffscreenOptions& options);

}  // namespace bm::render
