#include "io/png.h"

#include <string>

#include <stb_image.h>
#include <stb_image_write.h>

namespace bm::io {
namespace {
void appendBytes(void* ctx, void* data, int size) {
  auto* out = static_cast<std::string*>(ctx);
  out->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

bool encodePng(int width, int height, const std::vector<std::uint8_t>& rgba, std::string& bytes, std::string& error) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * height * 4) {
    error = "image size does not match its pixels";
    return false;
  }
  bytes.clear();
  if (!stbi_write_png_to_func(appendBytes, &bytes, width, height, 4, rgba.data(), width * 4)) {
    error = "PNG encoding failed";
    return false;
  }
  return true;
}

WriteResult writePng(const std::filesystem::path& target, int width, int height,
                     const std::vector<std::uint8_t>& rgba) {
  std::string bytes, error;
  if (!encodePng(width, height, rgba, bytes, error)) return {false, target.string() + ": " + error};
  return writeFileAtomic(target, bytes);
}

bool readPng(const std::filesystem::path& file, int& width, int& height, std::vector<std::uint8_t>& rgba,
             std::string& error) {
  int channels = 0;
  stbi_uc* pixels = stbi_load(file.c_str(), &width, &height, &channels, 4);
  if (!pixels) {
    error = file.string() + ": cannot read the PNG (" + std::string(stbi_failure_reason()) + ")";
    return false;
  }
  rgba.assign(pixels, pixels + std::size_t(width) * std::size_t(height) * 4);
  stbi_image_free(pixels);
  return true;
}

}  // namespace bm::io
