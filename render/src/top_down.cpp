#include "officebot/render/top_down.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "glyphs.hpp"
#include "overlay.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "officebot/render/scene_renderer.hpp"

namespace officebot::render {
namespace {

using Eigen::Vector2d;

using detail::Canvas;
using detail::OverlayVertex;
using detail::Rgba;
using detail::rgba;
using detail::kOverlayVertexShader;
using detail::kOverlayFragmentShader;

const Rgba kOutline{25, 25, 25, 255};
const Rgba kLabel{45, 45, 45, 255};
const Rgba kLegendFrame{150, 150, 150, 255};
const Rgba kLegendFill{255, 255, 255, 235};
const Rgba kLightMark{200, 150, 20, 255};

}  // namespace

// --- TopDownView -------------------------------------------------------------------------------

TopDownView::TopDownView(const Eigen::AlignedBox2d& region, const TopDownOptions& options)
    : region_(region), scale_(options.pixels_per_metre), margin_(options.margin) {
  if (!(scale_ > 0)) throw std::invalid_argument("TopDownOptions: pixels_per_metre must be positive");
  // The region comes from float bounds: a size a hair above a whole pixel count is that count.
  const Vector2d size = region.sizes() * scale_;
  width_ = 2 * margin_ + static_cast<int>(std::ceil(size.x() - 1e-3)) + std::max(options.legend_width, 0);
  height_ = 2 * margin_ + static_cast<int>(std::ceil(size.y() - 1e-3));
}

Vector2d TopDownView::to_pixel(const Vector2d& world) const {
  return {margin_ + (world.x() - region_.min().x()) * scale_, margin_ + (region_.max().y() - world.y()) * scale_};
}

Vector2d TopDownView::to_world(const Vector2d& pixel) const {
  return {region_.min().x() + (pixel.x() - margin_) / scale_, region_.max().y() - (pixel.y() - margin_) / scale_};
}

Eigen::AlignedBox2d TopDownView::map_pixels() const {
  const Vector2d a = to_pixel({region_.min().x(), region_.max().y()});
  const Vector2d b = to_pixel({region_.max().x(), region_.min().y()});
  return {a, b};
}

// --- TopDownFigure -----------------------------------------------------------------------------

struct TopDownFigure::Impl {
  GlContext context;
  SceneRenderer renderer;
  TopDownOptions options;
  TopDownView view;
  float z_low = 0, z_high = 1;
  struct RoomLabel {
    std::string text;
    Vector2d centre;  // pixels
  };
  std::vector<RoomLabel> labels;
  std::vector<Vector2d> light_marks;  // pixels
  RenderTarget target;
  Program overlay;
  GLint u_size = -1, u_textured = -1, u_glyphs = -1;
  VertexArray vao;
  Buffer vbo;
  std::array<detail::GlyphAtlas, 2> atlases;  // 0: legend and scale, 1: room labels and title
  std::array<Texture, 2> glyph_textures;

  static Lighting figure_lighting(const TopDownOptions& o) {
    Lighting l = Lighting::flat();
    l.background = o.background;
    l.raised_height = 0.005f;  // above the floor
    l.raised_colour = o.wall_colour;
    return l;
  }

  Impl(const world::OfficeModel& office, const TopDownOptions& o, GlBackend backend)
      : context(backend), renderer(office, figure_lighting(o)), options(o) {
    Eigen::AlignedBox2d region;
    if (!office.bounds.isEmpty()) {
      region.extend(office.bounds.min().head<2>().cast<double>());
      region.extend(office.bounds.max().head<2>().cast<double>());
      z_low = office.bounds.min().z();
      z_high = office.bounds.max().z();
    }
    for (const auto& room : office.rooms) region.extend(room.region);
    if (region.isEmpty()) region = Eigen::AlignedBox2d(Vector2d(0, 0), Vector2d(1, 1));
    view = TopDownView(region, o);
    for (const auto& room : office.rooms) {
      const Vector2d c = room.region.center();
      // Above the room's centre (which shows the bare floor colour).
      const Vector2d at(c.x(), c.y() + 0.3 * room.region.sizes().y());
      labels.push_back({room.name.empty() ? "room " + std::to_string(room.id) : room.name, view.to_pixel(at)});
    }
    for (const auto& light : office.lights) light_marks.push_back(view.to_pixel(light.position.head<2>()));
    target = RenderTarget(view.width(), view.height(), o.samples);
    overlay = build_program("top-down overlay", kOverlayVertexShader, kOverlayFragmentShader);
    u_size = gl->GetUniformLocation(overlay.id(), "u_size");
    u_textured = gl->GetUniformLocation(overlay.id(), "u_textured");
    u_glyphs = gl->GetUniformLocation(overlay.id(), "u_glyphs");
    vao = VertexArray::create();
    vbo = Buffer::create();
    gl->BindVertexArray(vao.id());
    gl->BindBuffer(GL_ARRAY_BUFFER, vbo.id());
    const auto stride = static_cast<GLsizei>(sizeof(OverlayVertex));
    gl->EnableVertexAttribArray(0);
    gl->VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(OverlayVertex, x)));
    gl->EnableVertexAttribArray(1);
    gl->VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(OverlayVertex, u)));
    gl->EnableVertexAttribArray(2);
    gl->VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, colour)));
    gl->BindVertexArray(0);
    atlases[0] = detail::GlyphAtlas::build(0.5, 1);
    atlases[1] = detail::GlyphAtlas::build(0.75, 2);
    for (std::size_t i = 0; i < atlases.size(); ++i) {
      glyph_textures[i] = Texture::create();
      gl->BindTexture(GL_TEXTURE_2D, glyph_textures[i].id());
      gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      gl->TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlases[i].width, atlases[i].height, 0, GL_RED, GL_UNSIGNED_BYTE,
                   atlases[i].coverage.data());
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    gl->BindTexture(GL_TEXTURE_2D, 0);
  }

  ~Impl() {
    if (!context.is_current()) {
      try {
        context.make_current();
      } catch (...) {
      }
    }
  }

  // World -> clip: x, y through the view's pixel mapping; higher z nearer.
  [[nodiscard]] Eigen::Matrix4f scene_projection() const {
    const double w = view.width(), h = view.height(), s = view.pixels_per_metre();
    const Vector2d origin = view.to_pixel({0.0, 0.0});
    const double z0 = z_low - 0.01, z1 = z_high + 0.01;
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    // pixel x = origin.x + s x ; pixel y = origin.y - s y ; ndc = 2 pixel / size - 1
    m(0, 0) = 2.0 * s / w;
    m(0, 3) = 2.0 * origin.x() / w - 1.0;
    m(1, 1) = -2.0 * s / h;
    m(1, 3) = 2.0 * origin.y() / h - 1.0;
    m(2, 2) = -2.0 / (z1 - z0);
    m(2, 3) = 1.0 + 2.0 * z0 / (z1 - z0);
    return m.cast<float>();
  }

  void build_overlay(Canvas& canvas, const std::vector<Trajectory>& trajectories, const std::string& title) const {
    const auto& small = atlases[0];
    const auto& large = atlases[1];
    if (options.room_labels) {
      for (const auto& label : labels) {
        const double w = large.text_width(label.text);
        canvas.text(large, 1, label.centre + Vector2d(-0.5 * w, 0.5 * large.ascent), label.text, kLabel);
      }
    }
    if (options.light_marks) {
      const double r = 0.018 * view.pixels_per_metre();
      for (const auto& c : light_marks) canvas.ring(c, r, r + 2.0, kLightMark);
    }
    const Eigen::AlignedBox2d map = view.map_pixels();
    if (!title.empty())
      canvas.text(large, 1, Vector2d(map.min().x(), map.min().y() - 0.35 * options.margin), title, kLabel);
    if (options.scale_bar) {
      const double bar = 0.1 * view.pixels_per_metre();
      const Vector2d lo(map.min().x(), map.max().y() + 0.35 * options.margin);
      canvas.rect(lo, lo + Vector2d(bar, 4.0), kLabel);
      canvas.text(small, 0, lo + Vector2d(bar + 8.0, 5.0), "10 cm", kLabel);
    }
    const double m = options.marker_size;
    for (const auto& t : trajectories) {
      if (t.points.empty()) continue;
      std::vector<Vector2d> pixels;
      pixels.reserve(t.points.size());
      for (const auto& p : t.points) pixels.push_back(view.to_pixel(p));
      std::vector<Rgba> colours(t.points.size() > 1 ? t.points.size() - 1 : 0, rgba(t.colour));
      for (std::size_t i = 0; i < t.segment_colours.size(); ++i) colours[i] = rgba(t.segment_colours[i]);
      canvas.polyline(pixels, colours, options.line_width);
      // End square under the start circle, so a closed loop still shows where it began.
      const Vector2d e = pixels.back();
      canvas.rect(e - Vector2d(0.5 * m + 1.5, 0.5 * m + 1.5), e + Vector2d(0.5 * m + 1.5, 0.5 * m + 1.5), kOutline);
      canvas.rect(e - Vector2d(0.5 * m, 0.5 * m), e + Vector2d(0.5 * m, 0.5 * m), rgba(t.colour));
      canvas.disc(pixels.front(), 0.5 * m + 1.5, kOutline);
      canvas.disc(pixels.front(), 0.5 * m, rgba(t.colour));
    }
    if (options.legend_width > 0 && !trajectories.empty()) {
      const double x0 = map.max().x() + 0.5 * options.margin, x1 = view.width() - 0.5 * options.margin;
      const double row = small.ascent + small.descent + 10.0;
      const double y0 = map.min().y();
      const double y1 = y0 + 10.0 + row * static_cast<double>(trajectories.size() + 2) + 4.0;
      canvas.rect({x0, y0}, {x1, y1}, kLegendFill);
      canvas.rect_outline({x0, y0}, {x1, y1}, 1.0, kLegendFrame);
      double y = y0 + 10.0 + 0.5 * row;
      const double sample = 30.0;
      auto entry = [&](const std::string& text) {
        canvas.text(small, 0, Vector2d(x0 + 18.0 + sample, y + 0.5 * small.ascent), text, kLabel);
        y += row;
      };
      for (const auto& t : trajectories) {
        canvas.polyline({Vector2d(x0 + 10.0, y), Vector2d(x0 + 10.0 + sample, y)}, {rgba(t.colour)},
                        options.line_width);
        entry(t.label);
      }
      const double r = std::min(0.5 * m, 0.4 * row);
      const Vector2d c(x0 + 10.0 + 0.5 * sample, y);
      canvas.disc(c, r + 1.5, kOutline);
      canvas.disc(c, r, {255, 255, 255, 255});
      entry("start");
      const Vector2d s(x0 + 10.0 + 0.5 * sample, y);
      canvas.rect(s - Vector2d(r + 1.5, r + 1.5), s + Vector2d(r + 1.5, r + 1.5), kOutline);
      canvas.rect(s - Vector2d(r, r), s + Vector2d(r, r), {255, 255, 255, 255});
      entry("end");
    }
  }

  Image render(const std::vector<Trajectory>& trajectories, const world::SceneState& scene, const std::string& title) {
    for (const auto& t : trajectories) {
      if (!t.segment_colours.empty() && t.segment_colours.size() + 1 != t.points.size())
        throw std::invalid_argument("TopDownFigure: trajectory '" + t.label + "' has " +
                                    std::to_string(t.segment_colours.size()) + " segment colours for " +
                                    std::to_string(t.points.size()) + " points (expected points - 1, or none)");
    }
    context.make_current();
    target.bind();
    renderer.draw(scene, scene_projection(), true);

    Canvas canvas;
    build_overlay(canvas, trajectories, title);
    gl->Disable(GL_DEPTH_TEST);
    gl->Disable(GL_CULL_FACE);
    gl->Enable(GL_BLEND);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl->UseProgram(overlay.id());
    gl->Uniform2f(u_size, static_cast<float>(view.width()), static_cast<float>(view.height()));
    gl->Uniform1i(u_glyphs, 0);
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindVertexArray(vao.id());
    gl->BindBuffer(GL_ARRAY_BUFFER, vbo.id());
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(canvas.vertices.size() * sizeof(OverlayVertex)),
                 canvas.vertices.data(), GL_STREAM_DRAW);
    for (const auto& batch : canvas.batches) {
      if (batch.count <= 0) continue;
      gl->Uniform1i(u_textured, batch.atlas >= 0 ? 1 : 0);
      if (batch.atlas >= 0) gl->BindTexture(GL_TEXTURE_2D, glyph_textures[static_cast<std::size_t>(batch.atlas)].id());
      gl->DrawArrays(batch.mode, batch.first, batch.count);
    }
    gl->BindVertexArray(0);
    gl->Disable(GL_BLEND);
    Image image(view.width(), view.height());
    target.read_rgb(image.rgb.data());
    return image;
  }
};

TopDownFigure::TopDownFigure(const world::OfficeModel& office, const TopDownOptions& options)
    : TopDownFigure(office, options, gl_backend_from_environment()) {}
TopDownFigure::TopDownFigure(const world::OfficeModel& office, const TopDownOptions& options, GlBackend backend)
    : impl_(std::make_unique<Impl>(office, options, backend)) {}
TopDownFigure::~TopDownFigure() = default;
TopDownFigure::TopDownFigure(TopDownFigure&&) noexcept = default;
TopDownFigure& TopDownFigure::operator=(TopDownFigure&&) noexcept = default;

const TopDownView& TopDownFigure::view() const noexcept { return impl_->view; }
GlContext& TopDownFigure::context() noexcept { return impl_->context; }

Image TopDownFigure::render(const std::vector<Trajectory>& trajectories, const std::string& title) {
  impl_->context.make_current();
  return impl_->render(trajectories, impl_->renderer.start_state(), title);
}

Image TopDownFigure::render(const std::vector<Trajectory>& trajectories, const world::SceneState& scene,
                            const std::string& title) {
  return impl_->render(trajectories, scene, title);
}

}  // namespace officebot::render
