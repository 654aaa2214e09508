// Text on pictures: a TrueType typeface (the caller reads the file, io/font_file.h) drawn into
// RGBA images with anti-aliased glyphs (stb_truetype rasterises them). Pure CPU.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace bm::render {

// An image to draw on: width*height*4 bytes, top row first, straight alpha.
struct Canvas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  // Paints `colour` over pixel (x, y) with `coverage` 0..1 ("over": what is under shows through
  // where coverage < 1, a transparent pixel takes the colour). Outside the canvas: nothing.
  void blend(int x, int y, const glm::vec3& colour, float coverage);
  // A filled axis-aligned rectangle, its edges anti-aliased at fractional coordinates.
  void fillRect(float x0, float y0, float x1, float y1, const glm::vec3& colour);
};

class Typeface {
 public:
  // Null with `error` when the bytes are not a TrueType font.
  static std::unique_ptr<Typeface> fromTtf(std::vector<std::uint8_t> bytes, std::string& error);
  ~Typeface();
  Typeface(const Typeface&) = delete;
  Typeface& operator=(const Typeface&) = delete;

  // `pixels` is the em height. UTF-8 text; characters the font lacks draw as its missing glyph.
  float width(std::string_view text, float pixels) const;
  float ascent(float pixels) const;  // above the baseline, pixels
  // Draws `text` with its baseline at y = baseline, starting at x.
  void draw(Canvas& canvas, std::string_view text, float x, float baseline, float pixels,
            const glm::vec3& colour) const;

 private:
  Typeface() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bm::render
