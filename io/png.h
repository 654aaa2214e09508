// PNG writing (through stb), atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/atomic_file.h"

namespace bm::io {

// The PNG bytes of `rgba` (width*height*4 bytes, top row first); false with `error` when the
// size does not match the pixels or encoding fails.
bool encodePng(int width, int height, const std::vector<std::uint8_t>& rgba, std::string& bytes, std::string& error);

// encodePng, written atomically.
WriteResult writePng(const std::filesystem::path& target, int width, int height,
                     const std::vector<std::uint8_t>& rgba);

}  // namespace bm::io
