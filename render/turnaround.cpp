#include "render/turnaround.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace bm::render {

namespace {

// The layout, as fractions of a column's width.
constexpr float kPad = 0.06f;         // around a view inside its cell
constexpr float kLabelBand = 0.085f;  // the strip above a view that holds its label
constexpr float kLabelSize = 0.038f;  // label text (em)
constexpr float kTitleSize = 0.075f;  // the creature's name
constexpr float kTextSize = 0.036f;   // sizes and notes
constexpr float kRuleWidth = 0.0025f; // the lines between cells
constexpr float kBarHeight = 0.02f;   // the scale bar's thickness
constexpr float kInfoHeight = 0.55f;  // the second row is at least this tall: the info must fit
// The fifth view's cell is at least this many times the creature's height tall, so a three-quarter
// view of a long, flat creature still has room.
constexpr float kFifthHeightOfTall = 0.75f;
constexpr float kBarOfColumn = 0.6f;  // the scale bar is about this much of the info cell

const glm::vec3 kLabelColour{0.38f, 0.38f, 0.40f};

struct Cell {
  int x = 0, y = 0, w = 0, h = 0;  // the picture's place on the sheet (below its label band)
  OrbitCamera camera;
  std::string label;
  bool frame = false;  // framed on the points (the fifth view), else placed to the sheet's scale
};

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string sizeLabel(float metres) {
  char b[32];
  if (metres >= 1.0f) std::snprintf(b, sizeof b, "%.2f m", double(metres));
  else if (metres >= 0.01f) std::snprintf(b, sizeof b, "%.0f cm", double(metres * 100.0f));
  else std::snprintf(b, sizeof b, "%.1f mm", double(metres * 1000.0f));
  return b;
}

// Clip planes around `points` for an orthographic camera whose target and size are set.
void clipAround(OrbitCamera& cam, const std::vector<glm::vec3>& points) {
  float radius = 1e-4f;
  for (const glm::vec3& p : points) radius = std::max(radius, glm::length(p - cam.target));
  cam.distance = radius * 3.0f;
  cam.nearClip = std::max(cam.distance - radius * 1.5f, cam.distance * 1e-3f);
  cam.farClip = cam.distance + radius * 1.5f;
}

OrbitCamera orthoView(float yaw, float pitch) {
  OrbitCamera c;
  c.projection = Projection::Orthographic;
  c.yawDegrees = yaw;
  c.pitchDegrees = pitch;
  return c;
}

// The info cell: the title, the creature's size and the scale bar.
void drawInfo(Sheet& sheet, const TurnaroundSpec& spec, const Aabb& box, float col, int x, int y, int w, int h) {
  const Typeface& t = *spec.typeface;
  const glm::vec3 e = box.max - box.min;
  const float pad = kPad * col;
  const std::string lines[] = {"length " + sizeLabel(e.z), "height " + sizeLabel(e.y), "width " + sizeLabel(e.x)};
  // Everything below, in column widths: title, three lines, the bar with its labels, a note.
  const float needed = (kTitleSize * 1.6f + kTextSize * 1.7f * 3 + kBarHeight + kTextSize * 4.5f) * col;
  const float f = std::min(1.0f, float(h) / std::max(needed, 1.0f));
  float yy = float(y) + t.ascent(kTitleSize * col * f);
  const float xx = float(x) + pad;
  t.draw(sheet.image, spec.title.empty() ? "creature" : spec.title, xx, yy, kTitleSize * col * f, spec.cells.ink);
  yy += kTitleSize * col * f * 0.6f;
  for (const std::string& l : lines) {
    yy += kTextSize * col * f * 1.7f;
    t.draw(sheet.image, l, xx, yy, kTextSize * col * f, kLabelColour);
  }
  // The bar: alternating segments in a frame, "0" under its start and its length under its end.
  const float metres = niceLength(kBarOfColumn * float(w - 2 * int(pad)) / sheet.pixelsPerMetre);
  const float len = metres * sheet.pixelsPerMetre, bh = std::max(2.0f, kBarHeight * col * f);
  const float first = std::round(metres / std::pow(10.0f, std::floor(std::log10(metres))));
  const int segments = first == 2.0f ? 4 : 5;
  yy += kTextSize * col * f * 1.6f;
  const float frame = std::max(1.0f, bh * 0.12f);
  sheet.image.fillRect(xx, yy, xx + len, yy + bh, spec.cells.ink);
  for (int s = 0; s < segments; s += 2)
    sheet.image.fillRect(xx + len * float(s) / float(segments) + (s == 0 ? frame : 0), yy + frame,
                         xx + len * float(s + 1) / float(segments) - (s + 1 == segments ? frame : 0), yy + bh - frame,
                         pictureBackground(spec.cells));
  sheet.scaleBarX0 = xx;
  sheet.scaleBarX1 = xx + len;
  sheet.scaleBarY = yy + bh * 0.5f;
  sheet.scaleBarMetres = metres;
  const float textY = yy + bh + kTextSize * col * f * 1.3f;
  const std::string end = lengthLabel(metres);
  t.draw(sheet.image, "0", xx - t.width("0", kTextSize * col * f) * 0.5f, textY, kTextSize * col * f, spec.cells.ink);
  t.draw(sheet.image, end, xx + len - t.width(end, kTextSize * col * f) * 0.5f, textY, kTextSize * col * f,
         spec.cells.ink);
  t.draw(sheet.image, "front, side, back and top to this scale", xx, textY + kTextSize * col * f * 1.8f,
         kTextSize * col * f * 0.85f, kLabelColour);
}

}  // namespace

float niceLength(float about) {
  if (!(about > 0)) return 0;
  const float p = std::pow(10.0f, std::floor(std::log10(about)));
  for (float m : {5.0f, 2.0f, 1.0f})
    if (m * p <= about * 1.0001f) return m * p;
  return p;
}

std::string lengthLabel(float metres) {
  char b[32];
  if (metres >= 1.0f) std::snprintf(b, sizeof b, "%g m", double(metres));
  else if (metres >= 0.01f) std::snprintf(b, sizeof b, "%g cm", double(std::round(metres * 1000.0f) / 10.0f));
  else std::snprintf(b, sizeof b, "%g mm", double(std::round(metres * 10000.0f) / 10.0f));
  return b;
}

std::string renderTurnaround(SceneRenderer& renderer, const DrawList& list, const std::vector<glm::vec3>& points,
                             const TurnaroundSpec& spec, Sheet& out) {
  if (!spec.typeface) return "turnaround: no typeface for the labels";
  const Aabb box = bounds(points);
  if (box.empty()) return "turnaround: nothing to draw";
  const glm::vec3 e = glm::max(box.max - box.min, glm::vec3(1e-3f));
  const float longest = std::max(e.x, e.z), second = std::max(e.x, kFifthHeightOfTall * e.y);

  // The sheet's size and the orthographic scale (pixels per metre).
  const bool given = spec.width > 0 && spec.height > 0;
  const int sheetW = spec.width > 0 ? spec.width : kSheetWidth;
  const float col = float(sheetW) / 3.0f, pad = kPad * col, band = kLabelBand * col;
  float scale = (col - 2 * pad) / longest;
  const float tallest = given ? float(spec.height) : float(kMaxSheetHeight);
  scale = std::min(scale, (tallest - 2 * band - 4 * pad) / (e.y + second));
  if (!(scale > 0)) return "turnaround: " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " is too small for a sheet";
  const int row1 = int(std::lround(band + 2 * pad + e.y * scale));
  const int sheetH = given ? spec.height
                           : std::min(kMaxSheetHeight, row1 + int(std::lround(std::max(band + 2 * pad + second * scale,
                                                                                        kInfoHeight * col))));
  const int row2 = sheetH - row1;
  if (row2 <= int(band) + 2) return "turnaround: " + std::to_string(sheetW) + "x" + std::to_string(sheetH) + " is too small for a sheet";
  out.pixelsPerMetre = scale;
  out.image.width = sheetW;
  out.image.height = sheetH;
  const float alpha = spec.cells.transparent ? 0.0f : 1.0f;
  const glm::vec3 paper = pictureBackground(spec.cells);
  out.image.rgba.assign(std::size_t(sheetW) * std::size_t(sheetH) * 4, 0);
  for (std::size_t i = 0; i < out.image.rgba.size(); i += 4)
    for (int c = 0; c < 4; ++c)
      out.image.rgba[i + std::size_t(c)] = std::uint8_t(std::lround(255.0f * (c < 3 ? paper[c] * alpha : alpha)));

  auto colX = [&](int k) { return int(std::lround(float(k) * float(sheetW) / 3.0f)); };
  std::vector<Cell> cells;
  const char* names[] = {"front", "side", "back"};
  const float yaws[] = {0.0f, -90.0f, 180.0f};
  for (int k = 0; k < 3; ++k) {
    Cell c{colX(k), int(band), colX(k + 1) - colX(k), row1 - int(band), orthoView(yaws[k], 0), names[k]};
    // The ground line pad above the cell's bottom, the creature centred across.
    c.camera.orthoHeight = float(c.h) / scale;
    c.camera.target = {0.5f * (box.min.x + box.max.x), box.min.y + (0.5f * float(c.h) - pad) / scale,
                       0.5f * (box.min.z + box.max.z)};
    cells.push_back(c);
  }
  Cell top{colX(1), row1 + int(band), colX(2) - colX(1), row2 - int(band), orthoView(-90.0f, 90.0f), "top"};
  top.camera.orthoHeight = float(top.h) / scale;
  top.camera.target = box.centre();
  cells.push_back(top);
  Cell fifth{colX(2), row1 + int(band), colX(3) - colX(2), row2 - int(band), spec.cells.camera, spec.fifthLabel, true};
  cells.push_back(fifth);

  for (Cell& c : cells) {
    PictureSpec s = spec.cells;
    s.width = c.w;
    s.height = c.h;
    s.camera = c.camera;
    if (c.frame) framePicture(s.camera, pictureFramePoints(points, s.ground && s.look == PictureLook::Clay), c.w, c.h);
    else clipAround(s.camera, points);
    std::vector<std::uint8_t> rgba;
    if (std::string err = renderPicture(renderer, list, s, rgba); !err.empty()) return err;
    for (int y = 0; y < c.h; ++y)
      std::copy_n(&rgba[std::size_t(y) * std::size_t(c.w) * 4], std::size_t(c.w) * 4,
                  &out.image.rgba[(std::size_t(c.y + y) * std::size_t(sheetW) + std::size_t(c.x)) * 4]);
    spec.typeface->draw(out.image, upper(c.label), float(c.x) + pad, float(c.y) - band * 0.32f, kLabelSize * col,
                        kLabelColour);
  }
  // Rules between the cells.
  const float rule = std::max(1.0f, kRuleWidth * col);
  const glm::vec3 ruleColour = paper * 0.85f;
  out.image.fillRect(0, float(row1) - rule * 0.5f, float(sheetW), float(row1) + rule * 0.5f, ruleColour);
  for (int k = 1; k < 3; ++k)
    out.image.fillRect(float(colX(k)) - rule * 0.5f, 0, float(colX(k)) + rule * 0.5f, float(sheetH), ruleColour);
  drawInfo(out, spec, box, col, colX(0), row1 + int(band), colX(1) - colX(0), row2 - int(band) - int(pad));
  return {};
}

}  // namespace bm::render
