// PNG writing (through stb), atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"

namespace bm::io {

// `rgba` holds width*height*4 bytes, top row first.
WriteResult writePng(const std::filesystem::path& target, int width, int height,
                     const std::vector<std::uint8_t>& rgba);

}  // namespace bm::io
