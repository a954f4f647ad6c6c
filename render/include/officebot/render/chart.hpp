#pragma once
/// \file Line charts (panels of series with axes, ticks, titles and a legend), drawn by OSMesa
/// like the top-down figure and written with write_png: the figures of `officebot perceive`.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/core/image.hpp"
#include "officebot/render/context.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// One line: points in data units joined in order; a point with a NaN y breaks the line.
struct ChartSeries {
  std::string label;                     ///< legend text (series of several panels with one label share an entry)
  std::vector<Eigen::Vector2d> points;
  world::Rgb colour{0.1f, 0.1f, 0.1f};
  float line_width = 2.5f;               ///< pixels
  bool markers = true;                   ///< a disc at each point
};

struct ChartPanel {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  /// Axis ranges; NaN: from the data (y from 0 when the data are non-negative).
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
  /// Non-empty: a categorical x axis, x = 0 .. n-1 labelled with these.
  std::vector<std::string> x_categories;
};

struct ChartOptions {
  int panel_width = 420;   ///< pixels per panel
  int panel_height = 320;
  int columns = 0;         ///< panels per row; 0 = all in one row
  int legend_width = 190;  ///< pixels right of the panels; 0 = no legend
  int samples = 4;         ///< multisampling; 0 = off
};

/// Renders charts through its own GL context (made in the constructing thread; render() makes
/// it current).
class ChartFigure {
 public:
  explicit ChartFigure(const ChartOptions& options = {});
  ~ChartFigure();
  ChartFigure(ChartFigure&&) noexcept;
  ChartFigure& operator=(ChartFigure&&) noexcept;

  /// Throws std::invalid_argument for no panels.
  [[nodiscard]] Image render(const std::vector<ChartPanel>& panels, const std::string& title = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
