// Charts through PLplot's C++ binding (plstream), pngcairo driver.
#include "officebot/lab/charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <unistd.h>

#include <plplot/plstream.h>

namespace officebot::lab::charts {
namespace {

namespace fs = std::filesystem;

// cmap0: 0 background, 1 ink, 2 grid, 3..12 the series colours (Tableau 10), 13 the paper's marker,
// 14 a scratch slot for translucent fills.
constexpr int kInk = 1, kGrid = 2, kFirstSeries = 3, kSeriesCount = 10, kPaper = 13, kScratch = 14;
constexpr PLINT kPalette[15][3] = {{255, 255, 255}, {30, 30, 30},   {205, 205, 205}, {31, 119, 180}, {255, 127, 14},
                                   {44, 160, 44},   {214, 39, 40},  {148, 103, 189}, {140, 86, 75},  {227, 119, 194},
                                   {127, 127, 127}, {188, 189, 34}, {23, 190, 207},  {200, 0, 0},    {0, 0, 0}};

int series_colour(std::size_t i) { return kFirstSeries + static_cast<int>(i % kSeriesCount); }

// One PNG page: a plstream set up with our palette; the file appears (by rename) when it closes.
class Page {
 public:
  Page(const fs::path& png, Size size) : png_(png) {
    tmp_ = png.parent_path() / ("." + png.filename().string() + "." + std::to_string(::getpid()) + ".tmp");
    pls_ = std::make_unique<plstream>();
    pls_->sdev("pngcairo");
    pls_->sfnam(tmp_.c_str());
    pls_->spage(0, 0, size.width, size.height, 0, 0);
    PLINT r[15], g[15], b[15];
    for (int i = 0; i < 15; ++i) r[i] = kPalette[i][0], g[i] = kPalette[i][1], b[i] = kPalette[i][2];
    pls_->scmap0(r, g, b, 15);
    pls_->init();
    pls_->adv(0);
    pls_->schr(0, 0.9);
    pls_->col0(kInk);
  }
  Page(const Page&) = delete;
  Page& operator=(const Page&) = delete;
  ~Page() {
    if (pls_) {
      pls_.reset();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  plstream& operator*() { return *pls_; }
  plstream* operator->() { return pls_.get(); }
  // Ends the stream (PLplot writes the file then) and moves it into place.
  void close() {
    pls_.reset();
    if (!fs::exists(tmp_)) throw std::runtime_error("PLplot wrote no file for " + png_.string());
    fs::rename(tmp_, png_);
  }

 private:
  fs::path png_, tmp_;
  std::unique_ptr<plstream> pls_;
};

// Frame, grid lines, axis labels and title in the current window.
void frame(plstream& p, const char* xopt, const char* yopt, const std::string& xlabel, const std::string& ylabel,
           const std::string& title) {
  p.col0(kGrid);
  p.box("g", 0, 0, "g", 0, 0);
  p.col0(kInk);
  p.box(xopt, 0, 0, yopt, 0, 0);
  p.lab(xlabel.c_str(), ylabel.c_str(), title.c_str());
}

// A legend of colour boxes or lines, top right inside the plot.
void legend(plstream& p, const std::vector<std::string>& names, const std::vector<int>& colours, bool lines,
            const std::vector<bool>& symbol = {}) {
  const auto n = static_cast<PLINT>(names.size());
  if (n == 0) return;
  std::vector<PLINT> opt(n), text_colours(n, kInk), box_colours(n), patterns(n, 0), line_colours(n), styles(n, 1),
      sym_colours(n), sym_numbers(n, 1);
  std::vector<PLFLT> box_scales(n, 0.8), box_widths(n, 1), line_widths(n, 2), sym_scales(n, 1.2);
  std::vector<const char*> text(n), symbols(n, "#(2867)");
  for (PLINT i = 0; i < n; ++i) {
    const bool sym = i < static_cast<PLINT>(symbol.size()) && symbol[i];
    opt[i] = sym ? PL_LEGEND_SYMBOL : lines ? PL_LEGEND_LINE : PL_LEGEND_COLOR_BOX;
    text[i] = names[i].c_str();
    box_colours[i] = line_colours[i] = sym_colours[i] = colours[i];
  }
  PLFLT w = 0, h = 0;
  p.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE,
           0.02, 0.02, 0.08, 0, kInk, 1, 0, 0, n, opt.data(), 1.0, 0.8, 2.0, 0.0, text_colours.data(), text.data(),
           box_colours.data(), patterns.data(), box_scales.data(), box_widths.data(), line_colours.data(),
           styles.data(), line_widths.data(), sym_colours.data(), sym_scales.data(), sym_numbers.data(),
           symbols.data());
}

void rect(plstream& p, double x0, double x1, double y0, double y1) {
  PLFLT x[4] = {x0, x1, x1, x0}, y[4] = {y0, y0, y1, y1};
  p.fill(4, x, y);
}

void outline(plstream& p, double x0, double x1, double y0, double y1) {
  PLFLT x[5] = {x0, x1, x1, x0, x0}, y[5] = {y0, y0, y1, y1, y0};
  p.line(5, x, y);
}

std::pair<double, double> nice_range(double lo, double hi, bool from_zero) {
  if (from_zero) lo = std::min(lo, 0.0);
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.08 * (hi - lo);
  return {from_zero && lo >= 0 ? 0.0 : lo - pad, hi + pad};
}

std::string fmt(double v) {
  char buf[32];
  if (std::fabs(v) >= 100 || v == std::floor(v)) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.2g", v);
  }
  return buf;
}

}  // namespace

void bar_chart(const fs::path& png, const Bars& bars, Size size) {
  const std::size_t n = bars.labels.size();
  if (bars.mean.size() != n) throw std::invalid_argument("bar_chart: one mean per label");
  double hi = 0, lo = 0;
  bool any_paper = false;
  auto see = [&](double v) {
    if (std::isfinite(v)) hi = std::max(hi, v), lo = std::min(lo, v);
  };
  for (std::size_t i = 0; i < n; ++i) {
    see(bars.mean[i]);
    if (i < bars.high.size()) see(bars.high[i]);
    if (i < bars.paper.size() && std::isfinite(bars.paper[i])) see(bars.paper[i]), any_paper = true;
  }
  const auto [y0, y1] = nice_range(lo, hi * 1.15, true);
  Page page(png, size);
  plstream& p = *page;
  p.vpor(0.1, 0.96, 0.12, 0.9);
  p.wind(0, static_cast<double>(n), y0, y1);
  frame(p, "bc", "bcnstv", "", bars.ylabel, bars.title);
  // With the paper's numbers: ours (one colour) and the paper's (grey) side by side per label.
  const double w = any_paper ? 0.34 : 0.6;
  constexpr int kPaperFill = 10;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = static_cast<double>(i) + 0.5;
    const double ours = any_paper ? c - 0.18 : c;
    const double theirs = c + 0.18;
    if (std::isfinite(bars.mean[i])) {
      p.col0(any_paper ? series_colour(0) : series_colour(i));
      rect(p, ours - w / 2, ours + w / 2, 0, bars.mean[i]);
      p.col0(kInk);
      outline(p, ours - w / 2, ours + w / 2, 0, bars.mean[i]);
    }
    double top = bars.mean[i];
    if (i < bars.low.size() && i < bars.high.size() && std::isfinite(bars.low[i]) && std::isfinite(bars.high[i])) {
      PLFLT x[1] = {ours}, lo_[1] = {bars.low[i]}, hi_[1] = {bars.high[i]};
      p.width(2);
      p.erry(1, x, lo_, hi_);
      p.width(1);
      top = bars.high[i];
    }
    if (std::isfinite(bars.mean[i])) p.ptex(ours, top + 0.015 * (y1 - y0), 1, 0, 0.5, fmt(bars.mean[i]).c_str());
    if (i < bars.paper.size() && std::isfinite(bars.paper[i])) {
      p.col0(kPaperFill);
      rect(p, theirs - w / 2, theirs + w / 2, 0, bars.paper[i]);
      p.col0(kInk);
      outline(p, theirs - w / 2, theirs + w / 2, 0, bars.paper[i]);
      p.ptex(theirs, bars.paper[i] + 0.015 * (y1 - y0), 1, 0, 0.5, fmt(bars.paper[i]).c_str());
    }
    p.mtex("b", 1.5, (static_cast<double>(i) + 0.5) / static_cast<double>(n), 0.5, bars.labels[i].c_str());
  }
  if (any_paper) legend(p, {"ours: mean, 95 % CI", bars.paper_label}, {series_colour(0), kPaperFill}, false);
  page.close();
}

void histogram_chart(const fs::path& png, const std::string& title, const std::string& xlabel,
                     const std::vector<Series>& series, int bins, Size size) {
  if (bins < 1) throw std::invalid_argument("histogram_chart: bins must be >= 1");
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : series) {
    for (double v : s.values) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) lo -= 0.5, hi += 0.5;
  const double w = (hi - lo) / bins;
  std::vector<std::vector<double>> counts(series.size(), std::vector<double>(static_cast<std::size_t>(bins), 0));
  double top = 1;
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (double v : series[s].values) {
      const auto b = std::min(static_cast<std::size_t>((v - lo) / w), static_cast<std::size_t>(bins - 1));
      top = std::max(top, ++counts[s][b]);
    }
  }
  Page page(png, size);
  plstream& p = *page;
  p.vpor(0.1, 0.96, 0.12, 0.9);
  p.wind(lo, hi, 0, top * 1.15);
  frame(p, "bcnst", "bcnstv", xlabel, "trials", title);
  std::vector<std::string> names;
  std::vector<int> colours;
  std::vector<PLFLT> edges(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) edges[static_cast<std::size_t>(b)] = lo + b * w;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const int c = series_colour(s);
    p.scol0a(kScratch, kPalette[c][0], kPalette[c][1], kPalette[c][2], series.size() > 1 ? 0.45 : 0.8);
    p.col0(kScratch);
    for (int b = 0; b < bins; ++b) {
      if (counts[s][static_cast<std::size_t>(b)] > 0) rect(p, lo + b * w, lo + (b + 1) * w, 0, counts[s][static_cast<std::size_t>(b)]);
    }
    p.col0(c);
    p.width(1.5);
    p.bin(bins, edges.data(), counts[s].data(), PL_BIN_NOEXPAND);
    p.width(1);
    names.push_back(series[s].name + " (n = " + std::to_string(series[s].values.size()) + ")");
    colours.push_back(c);
  }
  legend(p, names, colours, false);
  page.close();
}

void heatmap_chart(const fs::path& png, const Heatmap& map, Size size) {
  const auto nx = static_cast<PLINT>(map.xs.size()), ny = static_cast<PLINT>(map.ys.size());
  if (nx == 0 || ny == 0 || map.values.size() != map.ys.size()) throw std::invalid_argument("heatmap_chart: bad grid");
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& row : map.values) {
    for (double v : row) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) hi = lo + 1;
  Page page(png, size);
  plstream& p = *page;
  // cmap1: a light-to-dark blue ramp (RGB, linear).
  PLFLT pos[2] = {0, 1}, r[2] = {0.94, 0.03}, g[2] = {0.96, 0.19}, b[2] = {1.0, 0.42};
  p.scmap1l(true, 2, pos, r, g, b);
  p.vpor(0.17, 0.84, 0.12, 0.9);
  p.wind(0, nx, 0, ny);
  // One filled cell per value, coloured from cmap1 by its place in [lo, hi]; NaN cells stay blank.
  for (PLINT x = 0; x < nx; ++x) {
    for (PLINT y = 0; y < ny; ++y) {
      const double v = map.values[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      if (!std::isfinite(v)) continue;
      p.col1((v - lo) / (hi - lo));
      rect(p, x, x + 1, y, y + 1);
    }
  }
  p.col0(kInk);
  p.box("bc", 1, 0, "bc", 1, 0);
  p.lab(map.xlabel.c_str(), "", map.title.c_str());
  p.mtex("l", 6.0, 0.5, 0.5, map.ylabel.c_str());  // clear of the row labels
  for (PLINT x = 0; x < nx; ++x) {
    p.col0(kInk);
    p.mtex("b", 1.5, (x + 0.5) / nx, 0.5, map.xs[static_cast<std::size_t>(x)].c_str());
    for (PLINT y = 0; y < ny; ++y) {
      const double v = map.values[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      if (!std::isfinite(v)) continue;
      p.col0((v - lo) / (hi - lo) > 0.55 ? 0 : kInk);
      p.ptex(x + 0.5, y + 0.5, 1, 0, 0.5, fmt(v).c_str());
    }
  }
  p.col0(kInk);
  for (PLINT y = 0; y < ny; ++y) p.mtex("lv", 1.0, (y + 0.5) / ny, 1.0, map.ys[static_cast<std::size_t>(y)].c_str());
  // A colour bar to the right.
  PLFLT w = 0, h = 0;
  PLINT label_opts[1] = {PL_COLORBAR_LABEL_BOTTOM};
  const char* labels[1] = {map.value_label.c_str()};
  const char* axis[1] = {"bcvtm"};
  PLFLT ticks[1] = {0};
  PLINT sub_ticks[1] = {0};
  PLINT n_values[1] = {2};
  PLFLT range[2] = {lo, hi};
  const PLFLT* values[1] = {range};
  p.colorbar(&w, &h, PL_COLORBAR_GRADIENT, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.02, 0, 0.04,
             0.8, 0, kInk, 1, 0, 0, 0, 0, 1, label_opts, labels, 1, axis, ticks, sub_ticks, n_values, values);
  page.close();
}

void timeline_chart(const fs::path& png, const std::string& title, const std::string& xlabel,
                    const std::vector<Segment>& segments, const std::vector<Event>& events, Size size) {
  std::vector<std::string> lanes;
  double end = 1;
  for (const auto& s : segments) {
    if (std::find(lanes.begin(), lanes.end(), s.lane) == lanes.end()) lanes.push_back(s.lane);
    end = std::max(end, s.end);
  }
  for (const auto& e : events) end = std::max(end, e.at);
  const auto n = static_cast<double>(std::max<std::size_t>(lanes.size(), 1));
  Page page(png, size);
  plstream& p = *page;
  p.vpor(0.16, 0.97, 0.12, 0.86);
  p.wind(0, end * 1.02, 0, n);
  frame(p, "bcnst", "bc", xlabel, "", title);
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    const double y = n - static_cast<double>(l) - 0.5;
    p.col0(kInk);
    p.mtex("lv", 1.0, y / n, 1.0, lanes[l].c_str());
  }
  p.schr(0, 0.7);
  for (const auto& s : segments) {
    const auto l = static_cast<std::size_t>(std::find(lanes.begin(), lanes.end(), s.lane) - lanes.begin());
    const double y = n - static_cast<double>(l) - 0.5;
    p.col0(series_colour(l));
    rect(p, s.start, s.end, y - 0.3, y + 0.3);
    p.col0(kInk);
    outline(p, s.start, s.end, y - 0.3, y + 0.3);
    // A label where there is room for it (about 7 characters per 10 % of the width).
    if ((s.end - s.start) / end > 0.012 * static_cast<double>(s.label.size())) {
      p.col0(0);
      p.ptex(0.5 * (s.start + s.end), y - 0.08, 1, 0, 0.5, s.label.c_str());
    }
  }
  p.col0(kPaper);
  p.lsty(2);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    p.join(e.at, 0, e.at, n);
    // Vertical, hanging from the top edge, just right of its line.
    p.ptex(e.at + 0.004 * end, n - 0.01 * n - 0.12 * static_cast<double>(i % 2), 0, 1, 1.0, e.label.c_str());
  }
  p.lsty(1);
  page.close();
}

void line_chart(const fs::path& png, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                const std::vector<Line>& lines, const std::vector<Event>& markers, Size size) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& l : lines) {
    for (double v : l.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (double v : l.y) {
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (!(x1 > x0)) x1 = x0 + 1;
  auto [ylo, yhi] = nice_range(y0, y1 + 0.15 * (y1 - y0), false);
  // Rates (precision, recall, success) keep their natural axis.
  if (y0 >= 0.0 && y1 <= 1.0) {
    ylo = 0.0;
    yhi = 1.3;
  }
  Page page(png, size);
  plstream& p = *page;
  p.vpor(0.1, 0.96, 0.12, 0.9);
  p.wind(x0, x1, ylo, yhi);
  frame(p, "bcnst", "bcnstv", xlabel, ylabel, title);
  p.col0(kGrid);
  p.lsty(2);
  for (const auto& m : markers) p.join(m.at, ylo, m.at, yhi);
  p.lsty(1);
  std::vector<std::string> names;
  std::vector<int> colours;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    p.col0(series_colour(i));
    p.width(1.5);
    p.line(static_cast<PLINT>(std::min(lines[i].x.size(), lines[i].y.size())), lines[i].x.data(), lines[i].y.data());
    p.width(1);
    names.push_back(lines[i].name);
    colours.push_back(series_colour(i));
  }
  legend(p, names, colours, true);
  page.close();
}

std::string plplot_version() {
  char buf[80] = {};
  plgver(buf);
  return buf;
}

}  // namespace officebot::lab::charts
