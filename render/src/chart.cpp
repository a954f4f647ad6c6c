#include "officebot/render/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glyphs.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "overlay.hpp"

namespace officebot::render {
namespace {

using detail::Canvas;
using detail::OverlayVertex;
using detail::Rgba;
using Eigen::Vector2d;

const Rgba kInk{40, 40, 40, 255};
const Rgba kAxis{90, 90, 90, 255};
const Rgba kGrid{225, 225, 225, 255};
const Rgba kLegendFrame{160, 160, 160, 255};

constexpr int kTitleHeight = 36;
constexpr int kLeft = 58, kRight = 14, kTop = 46, kBottom = 48;  // inside a panel, around the plot

// Tick step: 1, 2 or 5 times a power of ten, for about `n` ticks over `span`.
double nice_step(double span, int n) {
  if (!(span > 0)) return 1;
  const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw))), f = raw / p;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
}

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : std::min(4, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

struct Range {
  double lo = 0, hi = 1;
};

Range data_range(const ChartPanel& p, bool x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : p.series)
    for (const auto& q : s.points) {
      const double v = x ? q.x() : q.y();
      if (!std::isfinite(v) || !std::isfinite(x ? q.y() : q.x())) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) return {0, 1};
  if (!x && lo >= 0) lo = 0;
  if (hi - lo < 1e-12) hi = lo + 1;
  return {lo, hi};
}

}  // namespace

struct ChartFigure::Impl {
  GlContext context;
  ChartOptions options;
  Program overlay;
  GLint u_size = -1, u_textured = -1, u_glyphs = -1;
  VertexArray vao;
  Buffer vbo;
  std::array<detail::GlyphAtlas, 2> atlases;  // 0: ticks and legend, 1: titles
  std::array<Texture, 2> glyph_textures;
  RenderTarget target;

  explicit Impl(const ChartOptions& o) : context(), options(o) {
    overlay = build_program("chart overlay", detail::kOverlayVertexShader, detail::kOverlayFragmentShader);
    u_size = glGetUniformLocation(overlay.id(), "u_size");
    u_textured = glGetUniformLocation(overlay.id(), "u_textured");
    u_glyphs = glGetUniformLocation(overlay.id(), "u_glyphs");
    vao = VertexArray::create();
    vbo = Buffer::create();
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    const auto stride = static_cast<GLsizei>(sizeof(OverlayVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(OverlayVertex, x)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(OverlayVertex, u)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, colour)));
    glBindVertexArray(0);
    atlases[0] = detail::GlyphAtlas::build(0.42, 1);
    atlases[1] = detail::GlyphAtlas::build(0.55, 1);
    for (std::size_t i = 0; i < atlases.size(); ++i) {
      glyph_textures[i] = Texture::create();
      glBindTexture(GL_TEXTURE_2D, glyph_textures[i].id());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlases[i].width, atlases[i].height, 0, GL_RED, GL_UNSIGNED_BYTE,
                   atlases[i].coverage.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  ~Impl() {
    if (!context.is_current()) {
      try {
        context.make_current();
      } catch (...) {
      }
    }
  }

  void panel(Canvas& c, const ChartPanel& p, Vector2d origin) const {
    const auto& small = atlases[0];
    const auto& large = atlases[1];
    const double w = options.panel_width, h = options.panel_height;
    const Vector2d lo = origin + Vector2d(kLeft, kTop), hi = origin + Vector2d(w - kRight, h - kBottom);
    const bool categorical = !p.x_categories.empty();
    Range xr = categorical ? Range{-0.5, static_cast<double>(p.x_categories.size()) - 0.5} : data_range(p, true);
    Range yr = data_range(p, false);
    if (std::isfinite(p.x_min)) xr.lo = p.x_min;
    if (std::isfinite(p.x_max)) xr.hi = p.x_max;
    if (std::isfinite(p.y_min)) yr.lo = p.y_min;
    if (std::isfinite(p.y_max)) yr.hi = p.y_max;
    if (!(xr.hi > xr.lo)) xr.hi = xr.lo + 1;
    if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1;
    const auto to_px = [&](const Vector2d& d) {
      return Vector2d(lo.x() + (d.x() - xr.lo) / (xr.hi - xr.lo) * (hi.x() - lo.x()),
                      hi.y() - (d.y() - yr.lo) / (yr.hi - yr.lo) * (hi.y() - lo.y()));
    };
    // Grid and ticks.
    const double ys = nice_step(yr.hi - yr.lo, 5);
    for (double v = std::ceil(yr.lo / ys - 1e-9) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
      const double y = to_px({xr.lo, v}).y();
      c.rect({lo.x(), y - 0.5}, {hi.x(), y + 0.5}, kGrid);
      const std::string t = tick_text(v, ys);
      c.text(small, 0, {lo.x() - 6 - small.text_width(t), y + 0.5 * small.ascent}, t, kInk);
    }
    if (categorical) {
      for (std::size_t i = 0; i < p.x_categories.size(); ++i) {
        const double x = to_px({static_cast<double>(i), yr.lo}).x();
        c.rect({x - 0.5, hi.y()}, {x + 0.5, hi.y() + 5}, kAxis);
        const std::string& t = p.x_categories[i];
        c.text(small, 0, {x - 0.5 * small.text_width(t), hi.y() + 8 + small.ascent}, t, kInk);
      }
    } else {
      const double xs = nice_step(xr.hi - xr.lo, 5);
      for (double v = std::ceil(xr.lo / xs - 1e-9) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
        const double x = to_px({v, yr.lo}).x();
        c.rect({x - 0.5, lo.y()}, {x + 0.5, hi.y()}, kGrid);
        c.rect({x - 0.5, hi.y()}, {x + 0.5, hi.y() + 5}, kAxis);
        const std::string t = tick_text(v, xs);
        c.text(small, 0, {x - 0.5 * small.text_width(t), hi.y() + 8 + small.ascent}, t, kInk);
      }
    }
    // Axes (left and bottom).
    c.rect({lo.x() - 1, lo.y()}, {lo.x() + 1, hi.y() + 1}, kAxis);
    c.rect({lo.x() - 1, hi.y() - 1}, {hi.x(), hi.y() + 1}, kAxis);
    // Labels: title above, y label above the axis (left-aligned), x label under the ticks.
    if (!p.title.empty()) c.text(large, 1, {lo.x(), origin.y() + 4 + large.ascent}, p.title, kInk);
    if (!p.y_label.empty()) c.text(small, 0, {origin.x() + 8, lo.y() - 12}, p.y_label, kAxis);
    if (!p.x_label.empty())
      c.text(small, 0, {0.5 * (lo.x() + hi.x()) - 0.5 * small.text_width(p.x_label), hi.y() + 20 + 2 * small.ascent},
             p.x_label, kAxis);
    // Series: polylines split at NaNs, points as discs, clipped to the plot by dropping outliers.
    for (const auto& s : p.series) {
      const Rgba colour = detail::rgba(s.colour);
      std::vector<Vector2d> run;
      auto flush = [&] {
        if (run.size() >= 2) c.polyline(run, std::vector<Rgba>(run.size() - 1, colour), s.line_width);
        run.clear();
      };
      for (const auto& q : s.points) {
        if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
          flush();
          continue;
        }
        const Vector2d d(q.x(), std::clamp(q.y(), yr.lo, yr.hi));
        run.push_back(to_px(d));
      }
      flush();
      if (s.markers)
        for (const auto& q : s.points)
          if (std::isfinite(q.x()) && std::isfinite(q.y()))
            c.disc(to_px({q.x(), std::clamp(q.y(), yr.lo, yr.hi)}), 1.6 * s.line_width, colour);
    }
  }

  Image render(const std::vector<ChartPanel>& panels, const std::string& title) {
    if (panels.empty()) throw std::invalid_argument("ChartFigure: no panels");
    const int n = static_cast<int>(panels.size());
    const int columns = options.columns > 0 ? std::min(options.columns, n) : n;
    const int rows = (n + columns - 1) / columns;
    const int legend = std::max(options.legend_width, 0);
    const int width = columns * options.panel_width + legend;
    const int height = kTitleHeight + rows * options.panel_height;
    context.make_current();
    if (target.empty() || target.width() != width || target.height() != height)
      target = RenderTarget(width, height, options.samples);
    target.bind();
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    Canvas canvas;
    if (!title.empty()) canvas.text(atlases[1], 1, {14.0, 10.0 + atlases[1].ascent}, title, kInk);
    for (int i = 0; i < n; ++i)
      panel(canvas, panels[static_cast<std::size_t>(i)],
            Vector2d((i % columns) * options.panel_width, kTitleHeight + (i / columns) * options.panel_height));
    if (legend > 0) {
      // One entry per distinct label, in first-seen order.
      std::vector<const ChartSeries*> entries;
      for (const auto& p : panels)
        for (const auto& s : p.series)
          if (!s.label.empty() && std::none_of(entries.begin(), entries.end(), [&](const ChartSeries* e) { return e->label == s.label; }))
            entries.push_back(&s);
      if (!entries.empty()) {
        const auto& small = atlases[0];
        const double row = small.ascent + small.descent + 10.0;
        const double x0 = columns * options.panel_width + 6.0, x1 = width - 10.0;
        const double y0 = kTitleHeight + kTop, y1 = y0 + 10 + row * static_cast<double>(entries.size());
        canvas.rect({x0, y0}, {x1, y1}, {255, 255, 255, 255});
        canvas.rect_outline({x0, y0}, {x1, y1}, 1.0, kLegendFrame);
        double y = y0 + 5 + 0.5 * row;
        for (const ChartSeries* s : entries) {
          const Rgba colour = detail::rgba(s->colour);
          canvas.polyline({Vector2d(x0 + 8, y), Vector2d(x0 + 34, y)}, {colour}, s->line_width);
          if (s->markers) canvas.disc({x0 + 21, y}, 1.6 * s->line_width, colour);
          canvas.text(small, 0, {x0 + 42, y + 0.5 * small.ascent}, s->label, kInk);
          y += row;
        }
      }
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(overlay.id());
    glUniform2f(u_size, static_cast<float>(width), static_cast<float>(height));
    glUniform1i(u_glyphs, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(canvas.vertices.size() * sizeof(OverlayVertex)),
                 canvas.vertices.data(), GL_STREAM_DRAW);
    for (const auto& batch : canvas.batches) {
      if (batch.count <= 0) continue;
      glUniform1i(u_textured, batch.atlas >= 0 ? 1 : 0);
      if (batch.atlas >= 0) glBindTexture(GL_TEXTURE_2D, glyph_textures[static_cast<std::size_t>(batch.atlas)].id());
      glDrawArrays(batch.mode, batch.first, batch.count);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    Image image(width, height);
    target.read_rgb(image.rgb.data());
    return image;
  }
};

ChartFigure::ChartFigure(const ChartOptions& options) : impl_(std::make_unique<Impl>(options)) {}
ChartFigure::~ChartFigure() = default;
ChartFigure::ChartFigure(ChartFigure&&) noexcept = default;
ChartFigure& ChartFigure::operator=(ChartFigure&&) noexcept = default;

Image ChartFigure::render(const std::vector<ChartPanel>& panels, const std::string& title) {
  return impl_->render(panels, title);
}

}  // namespace officebot::render
