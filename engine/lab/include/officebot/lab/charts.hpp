#pragma once
/// \file Charts drawn with PLplot's C++ API (plstream) to PNG through its pngcairo driver: bars
/// with confidence whiskers, histograms, heat maps, module timelines and line traces. Why PLplot:
/// docs/experiments.md §8. PLplot keeps global state: call these from one thread at a time (the
/// report is written by one thread). Each writes `png` atomically (a temporary file, then rename).
#include <filesystem>
#include <string>
#include <vector>

namespace officebot::lab::charts {

struct Size {
  int width = 960;
  int height = 600;
};

/// One bar per label: height `mean`, whisker [low, high] (NaN: no whisker), and when `paper` is
/// given (NaN entries skipped) the paper's value as a marker beside it.
struct Bars {
  std::string title, ylabel;
  std::vector<std::string> labels;
  std::vector<double> mean, low, high, paper;
  std::string paper_label = "paper";
};
void bar_chart(const std::filesystem::path& png, const Bars& bars, Size size = {});

struct Series {
  std::string name;
  std::vector<double> values;
};
/// Overlaid histograms on common bins over the range of all values (translucent fills).
void histogram_chart(const std::filesystem::path& png, const std::string& title, const std::string& xlabel,
                     const std::vector<Series>& series, int bins, Size size = {});

/// A grid of cells coloured by value (NaN: blank), each labelled with its value.
/// values[iy][ix] for x label ix and y label iy.
struct Heatmap {
  std::string title, xlabel, ylabel, value_label;
  std::vector<std::string> xs, ys;
  std::vector<std::vector<double>> values;
};
void heatmap_chart(const std::filesystem::path& png, const Heatmap& map, Size size = {});

/// Horizontal bars per lane (module) over steps, with event markers.
struct Segment {
  double start = 0;
  double end = 0;
  std::string lane;
  std::string label;
};
struct Event {
  double at = 0;
  std::string label;
};
void timeline_chart(const std::filesystem::path& png, const std::string& title, const std::string& xlabel,
                    const std::vector<Segment>& segments, const std::vector<Event>& events, Size size = {});

/// Lines y(x), with vertical markers at events (aligned with a timeline of the same run).
struct Line {
  std::string name;
  std::vector<double> x, y;
};
void line_chart(const std::filesystem::path& png, const std::string& title, const std::string& xlabel,
                const std::string& ylabel, const std::vector<Line>& lines, const std::vector<Event>& markers,
                Size size = {});

/// "5.15.0": the PLplot library's version.
[[nodiscard]] std::string plplot_version();

}  // namespace officebot::lab::charts
