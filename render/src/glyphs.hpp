#pragma once
// A glyph atlas for the ASCII printable characters, rasterised once on the CPU with OpenCV's
// Hershey font (cv::putText) and drawn in GL as textured quads: OSMesa makes the figure's pixels.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace officebot::render::detail {

struct GlyphAtlas {
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;  // cell in the atlas, pixels (row 0 = top)
    int advance = 0;                 // pen advance, pixels
    int origin_x = 0, origin_y = 0;  // pen position inside the cell (baseline)
  };
  int width = 0, height = 0;
  std::vector<std::uint8_t> coverage;  // width * height, 0..255, row 0 = top
  std::array<Glyph, 95> glyphs{};      // ' ' .. '~'
  int ascent = 0;                      // baseline to the top of capitals, pixels
  int descent = 0;                     // baseline to the lowest descender, pixels

  /// font_scale and thickness as cv::putText takes them (FONT_HERSHEY_SIMPLEX, anti-aliased).
  static GlyphAtlas build(double font_scale, int thickness);
  [[nodiscard]] const Glyph& glyph(char c) const;
  [[nodiscard]] int text_width(const std::string& text) const;
};

}  // namespace officebot::render::detail
