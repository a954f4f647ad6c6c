#pragma once
// 2D overlays drawn by GL over a figure (in figure pixels, y down): the triangle batches, strips
// and glyph quads of the top-down figure and the charts, and the shader that draws them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "glyphs.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render::detail {

using Eigen::Vector2d;

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

inline Rgba rgba(const world::Rgb& c, float alpha = 1.0f) {
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return {byte(c.r), byte(c.g), byte(c.b), byte(alpha)};
}

// Overlay vertices are in figure pixels (y down); u, v address the glyph atlas.
struct OverlayVertex {
  float x, y, u, v;
  std::uint8_t colour[4];
};
static_assert(sizeof(OverlayVertex) == 20);

constexpr const char* kOverlayVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  // Figure row 0 is GL row 0 (read back top row first), so y is not flipped.
  gl_Position = vec4(2.0 * a_pixel.x / u_size.x - 1.0, 2.0 * a_pixel.y / u_size.y - 1.0, 0.0, 1.0);
  v_uv = a_uv;
  v_colour = a_colour;
}
)";

constexpr const char* kOverlayFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_glyphs;
uniform int u_textured;
out vec4 o_colour;
void main() {
  float coverage = u_textured != 0 ? texture(u_glyphs, v_uv).r : 1.0;
  o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

// 2D geometry in draw order: batches of triangles, triangle strips or glyph quads.
class Canvas {
 public:
  struct Batch {
    GLenum mode;
    int atlas;  // -1: untextured
    GLint first;
    GLsizei count;
  };
  std::vector<OverlayVertex> vertices;
  std::vector<Batch> batches;

  void triangle(const Vector2d& a, const Vector2d& b, const Vector2d& c, Rgba colour) {
    open(GL_TRIANGLES, -1);
    push(a, colour);
    push(b, colour);
    push(c, colour);
    close();
  }
  void rect(const Vector2d& lo, const Vector2d& hi, Rgba colour) {
    triangle(lo, {hi.x(), lo.y()}, hi, colour);
    triangle(lo, hi, {lo.x(), hi.y()}, colour);
  }
  void rect_outline(const Vector2d& lo, const Vector2d& hi, double w, Rgba colour) {
    rect(lo, {hi.x(), lo.y() + w}, colour);
    rect({lo.x(), hi.y() - w}, hi, colour);
    rect({lo.x(), lo.y() + w}, {lo.x() + w, hi.y() - w}, colour);
    rect({hi.x() - w, lo.y() + w}, {hi.x(), hi.y() - w}, colour);
  }
  void disc(const Vector2d& centre, double radius, Rgba colour) {
    const int sides = std::clamp(static_cast<int>(radius * 2.5), 12, 64);
    for (int i = 0; i < sides; ++i) {
      const double a0 = 2 * std::numbers::pi * i / sides, a1 = 2 * std::numbers::pi * (i + 1) / sides;
      triangle(centre, centre + radius * Vector2d(std::cos(a0), std::sin(a0)),
               centre + radius * Vector2d(std::cos(a1), std::sin(a1)), colour);
    }
  }

  void ring(const Vector2d& centre, double inner, double outer, Rgba colour) {
    const int sides = std::clamp(static_cast<int>(outer * 2.5), 16, 96);
    for (int i = 0; i < sides; ++i) {
      const Vector2d d0(std::cos(2 * std::numbers::pi * i / sides), std::sin(2 * std::numbers::pi * i / sides));
      const Vector2d d1(std::cos(2 * std::numbers::pi * (i + 1) / sides), std::sin(2 * std::numbers::pi * (i + 1) / sides));
      triangle(centre + inner * d0, centre + outer * d0, centre + outer * d1, colour);
      triangle(centre + inner * d0, centre + outer * d1, centre + inner * d1, colour);
    }
  }

  // A thick polyline as triangle strips with mitred joins; turns sharper than 120 degrees end
  // the strip and get a round join. colours[i] is segment i's (points[i] -> points[i+1]).
  void polyline(const std::vector<Vector2d>& points, const std::vector<Rgba>& colours, double width) {
    std::vector<Vector2d> p;
    std::vector<Rgba> c;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (p.empty()) {
        p.push_back(points[i]);
      } else if ((points[i] - p.back()).norm() >= 0.25) {  // drop repeats (turning on the spot)
        c.push_back(colours[i - 1]);
        p.push_back(points[i]);
      }
    }
    if (p.size() < 2) return;
    const double h = 0.5 * width;
    auto perp = [](const Vector2d& a, const Vector2d& b) {
      const Vector2d d = (b - a).normalized();
      return Vector2d(-d.y(), d.x());
    };
    Vector2d n = perp(p[0], p[1]);
    begin_strip();
    pair(p[0], n * h, c[0]);
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Vector2d n_in = perp(p[i - 1], p[i]), n_out = perp(p[i], p[i + 1]);
      const Vector2d sum = n_in + n_out;
      const double cos_half = sum.norm() > 1e-9 ? sum.normalized().dot(n_in) : 0.0;
      if (cos_half < 0.5) {
        pair(p[i], n_in * h, c[i - 1]);
        end_strip();
        disc(p[i], h, c[i - 1]);
        begin_strip();
        pair(p[i], n_out * h, c[i]);
      } else {
        const Vector2d offset = sum.normalized() * (h / cos_half);
        pair(p[i], offset, c[i - 1]);
        if (!(c[i] == c[i - 1])) pair(p[i], offset, c[i]);
      }
    }
    n = perp(p[p.size() - 2], p.back());
    pair(p.back(), n * h, c.back());
    end_strip();
  }

  // Text with its baseline starting at `pen` (pixels), in atlas `which`.
  void text(const detail::GlyphAtlas& atlas, int which, Vector2d pen, const std::string& s, Rgba colour) {
    open(GL_TRIANGLES, which);
    double x = std::round(pen.x());
    const double y = std::round(pen.y());
    for (char ch : s) {
      const auto& g = atlas.glyph(ch);
      if (ch != ' ') {
        const double x0 = x - g.origin_x, y0 = y - g.origin_y;
        const float u0 = static_cast<float>(g.x) / atlas.width, v0 = static_cast<float>(g.y) / atlas.height;
        const float u1 = static_cast<float>(g.x + g.w) / atlas.width, v1 = static_cast<float>(g.y + g.h) / atlas.height;
        const OverlayVertex a = vertex({x0, y0}, colour, u0, v0), b = vertex({x0 + g.w, y0}, colour, u1, v0),
                            cc = vertex({x0 + g.w, y0 + g.h}, colour, u1, v1), d = vertex({x0, y0 + g.h}, colour, u0, v1);
        for (const auto& v : {a, b, cc, a, cc, d}) vertices.push_back(v);
      }
      x += g.advance;
    }
    close();
  }

 private:
  static OverlayVertex vertex(const Vector2d& p, Rgba colour, float u = 0, float v = 0) {
    return {static_cast<float>(p.x()), static_cast<float>(p.y()), u, v, {colour.r, colour.g, colour.b, colour.a}};
  }
  void push(const Vector2d& p, Rgba colour) { vertices.push_back(vertex(p, colour)); }
  void pair(const Vector2d& at, const Vector2d& offset, Rgba colour) {
    push(at + offset, colour);
    push(at - offset, colour);
  }
  // Triangles with the same texture merge into the previous batch.
  void open(GLenum mode, int atlas) {
    if (mode == GL_TRIANGLES && !batches.empty() && batches.back().mode == mode && batches.back().atlas == atlas)
      return;
    batches.push_back({mode, atlas, static_cast<GLint>(vertices.size()), 0});
  }
  void close() { batches.back().count = static_cast<GLsizei>(vertices.size()) - batches.back().first; }
  void begin_strip() { batches.push_back({GL_TRIANGLE_STRIP, -1, static_cast<GLint>(vertices.size()), 0}); }
  void end_strip() { close(); }
};

}  // namespace officebot::render::detail
