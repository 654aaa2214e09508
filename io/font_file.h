// The typeface of the labels on pictures (the turnaround sheet's view names, dimensions and scale
// bar): DejaVu Sans, from Debian's fonts-dejavu-core (a dependency, scripts/deps.sh), looked for
// where Debian, Fedora and Arch put it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bm::io {

struct FontFile {
  std::filesystem::path path;       // the file read
  std::vector<std::uint8_t> bytes;  // its contents (a TrueType font)
  std::string error;                // when no font was found: the folders looked in and the package
};

// The places looked in, in order.
const std::vector<std::filesystem::path>& labelFontPaths();

// The first of labelFontPaths() that can be read.
FontFile loadLabelFont();

}  // namespace bm::io
