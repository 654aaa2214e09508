// The clay tint of part i in the mesh exports' materials (the OBJ's .mtl, the merged glb): light,
// and a different hue for every part (golden-angle steps), so that neighbouring parts read apart
// in a viewport and no two materials are equal (importers merge equal materials, and their parts).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace bm::io {

inline std::array<float, 3> partTint(std::size_t i) {
  constexpr float kGoldenAngleTurns = 0.381966f;  // of a turn: hues never repeat
  constexpr float kSaturation = 0.22f, kValue = 0.84f;  // a light clay, still tinted
  const float h = std::fmod(static_cast<float>(i) * kGoldenAngleTurns, 1.0f) * 6.0f;
  const float c = kValue * kSaturation, x = c * (1.0f - std::fabs(std::fmod(h, 2.0f) - 1.0f)), m = kValue - c;
  const int sector = static_cast<int>(h) % 6;
  const std::array<std::array<float, 3>, 6> rgb{{{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const auto& t = rgb[static_cast<std::size_t>(sector)];
  return {t[0] + m, t[1] + m, t[2] + m};
}

}  // namespace bm::io
