#include "io/png.h"

#include <string>

#include <stb_image_write.h>

namespace bm::io {
namespace {
void appendBytes(void* ctx, void* data, int size) {
  auto* out = static_cast<std::string*>(ctx);
  out->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

WriteResult writePng(const std::filesystem::path& target, int width, int height,
                     const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * height * 4)
    return {false, target.string() + ": image size does not match its pixels"};
  std::string bytes;
  if (!stbi_write_png_to_func(appendBytes, &bytes, width, height, 4, rgba.data(), width * 4))
    return {false, target.string() + ": PNG encoding failed"};
  return writeFileAtomic(target, bytes);
}

}  // namespace bm::io
