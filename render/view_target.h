// A window's 3D view drawn multisampled while the window itself is not. A window framebuffer with
// samples makes everything drawn into it cost them, the whole UI included, which a software
// renderer (Mesa llvmpipe) pays in full: at 1400 x 860 a frame of the editor took 110 ms with a
// 4x window and 45 ms without. So the view is drawn into this target, the size of the view, and
// then resolved into the window's framebuffer at the view's place.
//
// Contract: needs a current GL 3.3 context; the target's GL objects belong to it (destroy the
// target with it current). prepare() keeps the objects while the size and samples stay the same.
#pragma once

#include <string>

namespace bm::render {

class ViewTarget {
 public:
  ViewTarget() = default;
  ~ViewTarget();
  ViewTarget(const ViewTarget&) = delete;
  ViewTarget& operator=(const ViewTarget&) = delete;

  // A target of width x height pixels with `samples` (clamped to GL_MAX_SAMPLES). False, with
  // the reason in `error`, when the driver cannot make it; the caller then draws directly.
  bool prepare(int width, int height, int samples, std::string& error);
  // Binds the target for drawing; the viewport covers it.
  void bind();
  // Resolves the samples and copies the picture into `framebuffer` (the window's, 0, unless a
  // test gives another) with its bottom-left corner at (x, y); leaves the default framebuffer bound.
  void present(int x, int y, unsigned framebuffer = 0);
  // Resolves the samples into the target's own texture (GL_TEXTURE_2D, RGBA8, bottom row first,
  // premultiplied) and returns its name, to draw the picture as an image (the import window's
  // preview); leaves the default framebuffer bound.
  unsigned resolveTexture();

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0, asked_ = 0;
  unsigned drawFbo_ = 0, drawColour_ = 0, drawDepth_ = 0;  // multisampled
  unsigned resolveFbo_ = 0, resolveColour_ = 0;            // the same format, one sample (a texture)
};

}  // namespace bm::render
