#include "render/text.h"

#include <algorithm>
#include <cmath>

// Debian's libstb holds the implementation (ImGui uses the same one): no STB_TRUETYPE_IMPLEMENTATION.
#include <stb_truetype.h>

namespace bm::render {

namespace {

// The code points of UTF-8 text; a malformed byte reads as U+FFFD.
std::vector<int> codepoints(std::string_view s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + std::size_t(len) > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    int cp = len == 1 ? c : c & (0x7F >> len);
    for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + std::size_t(k)]) & 0x3F);
    out.push_back(cp);
    i += std::size_t(len);
  }
  return out;
}

}  // namespace

void Canvas::blend(int x, int y, const glm::vec3& colour, float coverage) {
  if (x < 0 || y < 0 || x >= width || y >= height || coverage <= 0) return;
  std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
  const float a = std::min(coverage, 1.0f), under = p[3] / 255.0f;
  const float outA = a + under * (1.0f - a);
  for (int c = 0; c < 3; ++c) {
    const float v = (colour[c] * a + p[c] / 255.0f * under * (1.0f - a)) / std::max(outA, 1e-6f);
    p[c] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  p[3] = std::uint8_t(std::lround(outA * 255.0f));
}

void Canvas::fillRect(float x0, float y0, float x1, float y1, const glm::vec3& colour) {
  for (int y = std::max(0, int(std::floor(y0))); y < std::min(height, int(std::ceil(y1))); ++y) {
    const float cy = std::min(float(y + 1), y1) - std::max(float(y), y0);
    for (int x = std::max(0, int(std::floor(x0))); x < std::min(width, int(std::ceil(x1))); ++x) {
      const float cx = std::min(float(x + 1), x1) - std::max(float(x), x0);
      blend(x, y, colour, cx * cy);
    }
  }
}

struct Typeface::Impl {
  std::vector<std::uint8_t> bytes;
  stbtt_fontinfo info{};
};

Typeface::~Typeface() = default;

std::unique_ptr<Typeface> Typeface::fromTtf(std::vector<std::uint8_t> bytes, std::string& error) {
  std::unique_ptr<Typeface> t(new Typeface());
  t->impl_ = std::make_unique<Impl>();
  t->impl_->bytes = std::move(bytes);
  const unsigned char* data = t->impl_->bytes.data();
  const int offset = t->impl_->bytes.size() >= 12 ? stbtt_GetFontOffsetForIndex(data, 0) : -1;
  if (offset < 0 || !stbtt_InitFont(&t->impl_->info, data, offset)) {
    error = "not a TrueType font";
    return nullptr;
  }
  return t;
}

float Typeface::ascent(float pixels) const {
  int asc = 0, desc = 0, gap = 0;
  stbtt_GetFontVMetrics(&impl_->info, &asc, &desc, &gap);
  return float(asc) * stbtt_ScaleForMappingEmToPixels(&impl_->info, pixels);
}

float Typeface::width(std::string_view text, float pixels) const {
  const float scale = stbtt_ScaleForMappingEmToPixels(&impl_->info, pixels);
  const std::vector<int> cps = codepoints(text);
  float w = 0;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cps[i], &advance, &bearing);
    w += float(advance) * scale;
    if (i + 1 < cps.size()) w += float(stbtt_GetCodepointKernAdvance(&impl_->info, cps[i], cps[i + 1])) * scale;
  }
  return w;
}

void Typeface::draw(Canvas& canvas, std::string_view text, float x, float baseline, float pixels,
                    const glm::vec3& colour) const {
  const float scale = stbtt_ScaleForMappingEmToPixels(&impl_->info, pixels);
  const std::vector<int> cps = codepoints(text);
  std::vector<unsigned char> glyph;
  const float y = std::floor(baseline);
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const float fx = x - std::floor(x);  // the pen's sub-pixel position, rasterised exactly
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(&impl_->info, cps[i], scale, scale, fx, 0, &x0, &y0, &x1, &y1);
    const int gw = x1 - x0, gh = y1 - y0;
    if (gw > 0 && gh > 0) {
      glyph.assign(std::size_t(gw) * std::size_t(gh), 0);
      stbtt_MakeCodepointBitmapSubpixel(&impl_->info, glyph.data(), gw, gh, gw, scale, scale, fx, 0, cps[i]);
      const int ox = int(std::floor(x)) + x0, oy = int(y) + y0;
      for (int gy = 0; gy < gh; ++gy)
        for (int gx = 0; gx < gw; ++gx)
          canvas.blend(ox + gx, oy + gy, colour, glyph[std::size_t(gy) * std::size_t(gw) + std::size_t(gx)] / 255.0f);
    }
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cps[i], &advance, &bearing);
    x += float(advance) * scale;
    if (i + 1 < cps.size()) x += float(stbtt_GetCodepointKernAdvance(&impl_->info, cps[i], cps[i + 1])) * scale;
  }
}

}  // namespace bm::render
