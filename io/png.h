// PNG writing (through stb), atomically, and reading one (the window icon).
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

// The pixels of a PNG file as RGBA (width*height*4 bytes, top row first); false with `error`
// naming the file when it cannot be read or decoded.
bool readPng(const std::filesystem::path& file, int& width, int& height, std::vector<std::uint8_t>& rgba,
             std::string& error);

}  // namespace bm::io
