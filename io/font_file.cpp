#include "io/font_file.h"

#include <fstream>
#include <iterator>

namespace bm::io {

const std::vector<std::filesystem::path>& labelFontPaths() {
  static const std::vector<std::filesystem::path> paths = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",  // Debian, Ubuntu (fonts-dejavu-core)
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",  // Fedora
      "/usr/share/fonts/TTF/DejaVuSans.ttf",               // Arch
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",
  };
  return paths;
}

FontFile loadLabelFont() {
  FontFile f;
  for (const std::filesystem::path& p : labelFontPaths()) {
    std::ifstream in(p, std::ios::binary);
    if (!in) continue;
    f.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (f.bytes.empty()) continue;
    f.path = p;
    return f;
  }
  f.error = "no label font: DejaVu Sans is not in " + labelFontPaths().front().parent_path().string() +
            " or the other usual font folders (install the package fonts-dejavu-core)";
  return f;
}

}  // namespace bm::io
