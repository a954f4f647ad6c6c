#pragma once
/// \file The top-down figure: an orthographic render of the whole office from above with
/// trajectories, markers, room labels and a legend (the paper's Figs. 4 and 5), all drawn by
/// OSMesa; written as PNG with write_png.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "officebot/core/image.hpp"
#include "officebot/render/context.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/scene.hpp"

namespace officebot::render {

/// A path of the robot on the floor, drawn as a thick polyline.
struct Trajectory {
  std::string label;                     ///< legend text
  std::vector<Eigen::Vector2d> points;   ///< office frame, metres
  world::Rgb colour{0.1f, 0.1f, 0.1f};   ///< the line's colour (and its markers', legend's)
  /// Optional: one colour per segment (points.size() - 1 of them), e.g. by active behaviour
  /// module; empty = every segment in `colour`. Markers and legend stay in `colour`.
  std::vector<world::Rgb> segment_colours;
};

struct TopDownOptions {
  double pixels_per_metre = 500.0;  ///< 1.6 x 1.2 m office -> 800 x 600 px map
  int margin = 40;                  ///< pixels around the map (the title sits in the top one)
  int legend_width = 220;           ///< pixels right of the map for the legend; 0 = no legend
  float line_width = 3.5f;          ///< trajectory width, pixels
  float marker_size = 14.0f;        ///< start circle diameter and end square side, pixels
  int samples = 4;                  ///< multisampling for smooth edges; 0 = off
  world::Rgb background{1.0f, 1.0f, 1.0f};
  world::Rgb wall_colour{0.32f, 0.32f, 0.34f};  ///< static geometry above the floor, seen from above
  bool light_marks = true;          ///< a ring around each office light (where objects wait)
  bool room_labels = true;
  bool scale_bar = true;            ///< a 10 cm bar under the map
};

/// The figure's world -> pixel mapping. Pixel coordinates have (0, 0) at the top-left corner of
/// the top-left pixel; pixel (i, j) covers [i, i+1) x [j, j+1); y grows downwards (north is up).
class TopDownView {
 public:
  TopDownView() = default;
  TopDownView(const Eigen::AlignedBox2d& region, const TopDownOptions& options);
  [[nodiscard]] Eigen::Vector2d to_pixel(const Eigen::Vector2d& world) const;
  [[nodiscard]] Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const;
  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] double pixels_per_metre() const noexcept { return scale_; }
  /// The map's area in pixels (the office region), without margins and legend.
  [[nodiscard]] Eigen::AlignedBox2d map_pixels() const;
  [[nodiscard]] const Eigen::AlignedBox2d& region() const noexcept { return region_; }

 private:
  Eigen::AlignedBox2d region_;
  double scale_ = 1.0;
  int margin_ = 0, width_ = 0, height_ = 0;
};

/// Renders top-down figures of one office through its own GL context (made in the constructing
/// thread; render() makes it current). Floors show their room colours exactly (unshaded
/// materials), door frames their door colours (black when closed), lamps their lamp colour.
class TopDownFigure {
 public:
  /// On the backend of $OFFICEBOT_GL (GlContext()).
  explicit TopDownFigure(const world::OfficeModel& office, const TopDownOptions& options = {});
  TopDownFigure(const world::OfficeModel& office, const TopDownOptions& options, GlBackend backend);
  ~TopDownFigure();
  TopDownFigure(TopDownFigure&&) noexcept;
  TopDownFigure& operator=(TopDownFigure&&) noexcept;

  [[nodiscard]] const TopDownView& view() const noexcept;

  /// The office in its start state (doors as loaded) with the trajectories over it.
  /// Throws std::invalid_argument if a trajectory's segment_colours has the wrong length.
  [[nodiscard]] Image render(const std::vector<Trajectory>& trajectories, const std::string& title = {});
  /// The same with doors, objects and lights as in `scene`.
  [[nodiscard]] Image render(const std::vector<Trajectory>& trajectories, const world::SceneState& scene,
                             const std::string& title = {});

  [[nodiscard]] GlContext& context() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
