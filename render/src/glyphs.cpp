#include "glyphs.hpp"

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::render::detail {

GlyphAtlas GlyphAtlas::build(double font_scale, int thickness) {
  constexpr int kFace = cv::FONT_HERSHEY_SIMPLEX;
  constexpr int kColumns = 16;
  GlyphAtlas atlas;
  int baseline = 0;
  const cv::Size caps = cv::getTextSize("Hg", kFace, font_scale, thickness, &baseline);
  atlas.ascent = caps.height;
  atlas.descent = baseline;
  const int pad = thickness + 2;
  int cell_w = 0;
  for (int c = 32; c < 127; ++c)
    cell_w = std::max(cell_w, cv::getTextSize(std::string(1, static_cast<char>(c)), kFace, font_scale,
                                              thickness, nullptr).width);
  cell_w += 2 * pad;
  const int cell_h = atlas.ascent + atlas.descent + 2 * pad;
  const int rows = (95 + kColumns - 1) / kColumns;
  atlas.width = cell_w * kColumns;
  atlas.height = cell_h * rows;
  cv::Mat image(atlas.height, atlas.width, CV_8UC1, cv::Scalar(0));
  for (int c = 32; c < 127; ++c) {
    const int i = c - 32;
    Glyph& g = atlas.glyphs[static_cast<std::size_t>(i)];
    g.x = (i % kColumns) * cell_w;
    g.y = (i / kColumns) * cell_h;
    g.w = cell_w;
    g.h = cell_h;
    g.origin_x = pad;
    g.origin_y = pad + atlas.ascent;
    const std::string s(1, static_cast<char>(c));
    // getTextSize's width is the advance plus the stroke thickness.
    g.advance = cv::getTextSize(s, kFace, font_scale, thickness, nullptr).width - thickness;
    cv::Mat cell = image(cv::Rect(g.x, g.y, g.w, g.h));
    cv::putText(cell, s, cv::Point(g.origin_x, g.origin_y), kFace, font_scale, cv::Scalar(255), thickness,
                cv::LINE_AA);
  }
  atlas.coverage.assign(image.datastart, image.dataend);
  return atlas;
}

const GlyphAtlas::Glyph& GlyphAtlas::glyph(char c) const {
  const int i = (c >= 32 && c < 127) ? c - 32 : '?' - 32;
  return glyphs[static_cast<std::size_t>(i)];
}

int GlyphAtlas::text_width(const std::string& text) const {
  int w = 0;
  for (char c : text) w += glyph(c).advance;
  return w;
}

}  // namespace officebot::render::detail
