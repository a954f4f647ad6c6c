#include "officebot/perception/doors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <atomic>
#include <list>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::perception {

const DoorSighting* Findings::door(int room) const {
  for (const auto& d : doors) {
    if (d.room == room) return &d;
  }
  return nullptr;
}

void rgb_to_hsv(double r, double g, double b, double& h, double& s, double& v) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  v = mx;
  s = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    h = 0;
  } else if (mx == r) {
    h = 60.0 * std::fmod((g - b) / c + 6.0, 6.0);
  } else if (mx == g) {
    h = 60.0 * ((b - r) / c + 2.0);
  } else {
    h = 60.0 * ((r - g) / c + 4.0);
  }
}

// A class of pixels as bands on OpenCV's 8-bit HSV channels (H in [0, 180): degrees / 2; S and V
// in [0, 255]); on each channel the value must lie in one of the ranges (bounds inclusive, as
// cv::inRange takes them).
struct ClassBand {
  std::vector<std::pair<double, double>> channel[3];
};

namespace {

double sv(double x) { return std::clamp(x * 255.0, 0.0, 255.0); }

// Hue band of `hue` ± `tol` degrees (wrapping around red), with S and V in the given [0, 1] ranges.
ClassBand hue_band(double hue, double tol, double s_min, double s_max, double v_min, double v_max) {
  ClassBand b;
  double lo = (hue - tol) / 2.0, hi = (hue + tol) / 2.0;
  if (lo < 0 || hi >= 180) {
    if (lo < 0) lo += 180;
    if (hi >= 180) hi -= 180;
    b.channel[0] = {{lo, 180}, {0, hi}};
  } else {
    b.channel[0] = {{lo, hi}};
  }
  b.channel[1] = {{sv(s_min), sv(s_max)}};
  b.channel[2] = {{sv(v_min), sv(v_max)}};
  return b;
}

// Any hue; S and V in raw 8-bit bounds.
ClassBand any_hue(double s_lo, double s_hi, double v_lo, double v_hi) {
  ClassBand b;
  b.channel[0] = {{0, 180}};
  b.channel[1] = {{s_lo, s_hi}};
  b.channel[2] = {{v_lo, v_hi}};
  return b;
}

}  // namespace

// The tables of up to eight classes each; a class's bit is its index within its table.
std::vector<DoorDetector::ClassTable> DoorDetector::make_tables(const std::vector<ClassBand>& classes) {
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) ramp.at<std::uint8_t>(0, v) = static_cast<std::uint8_t>(v);
  std::vector<ClassTable> tables;
  for (std::size_t first = 0; first < classes.size(); first += 8) {
    ClassTable t;
    t.classes = static_cast<int>(std::min<std::size_t>(8, classes.size() - first));
    cv::Mat lut(1, 256, CV_8UC3, t.lut.data());
    for (int c = 0; c < t.classes; ++c) {
      const ClassBand& band = classes[first + static_cast<std::size_t>(c)];
      for (int k = 0; k < 3; ++k) {
        cv::Mat in = cv::Mat::zeros(1, 256, CV_8UC1), m;
        for (const auto& [lo, hi] : band.channel[k]) {
          cv::inRange(ramp, cv::Scalar(lo), cv::Scalar(hi), m);
          cv::bitwise_or(in, m, in);
        }
        for (int v = 0; v < 256; ++v) {
          if (in.at<std::uint8_t>(0, v) != 0) lut.at<cv::Vec3b>(0, v)[k] |= static_cast<std::uint8_t>(1u << c);
        }
      }
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

DoorGeometry door_geometry(const world::OfficeModel& office, const robot::RobotModel& robot) {
  DoorGeometry g;
  g.camera_height = robot.camera_mount.translation().z();
  // The optical axis is the camera's local +x.
  const Eigen::Vector3d axis = robot.camera_mount.rotation() * Eigen::Vector3d::UnitX();
  g.camera_pitch = std::atan2(axis.z(), axis.head<2>().norm());
  for (const world::Door& d : office.doors) {
    if (const int p = office.part_index(d.frame_node); p >= 0) {
      const auto& b = office.parts[static_cast<std::size_t>(p)].bounds;
      const double h = static_cast<double>(b.max().z()) - static_cast<double>(b.min().z());
      g.frame_height_min = g.frame_height_min > 0 ? std::min(g.frame_height_min, h) : h;
      g.frame_height_max = std::max(g.frame_height_max, h);
    }
    g.door_width_max = std::max(g.door_width_max, d.width);
  }
  if (g.frame_height_max <= 0) g.camera_height = 0;  // no door frames: nothing to compare a region with
  return g;
}

DoorDetector::DoorDetector(const world::OfficeModel& office, const robot::RobotModel& robot, DetectorConfig config)
    : DoorDetector(office, robot.camera, config, door_geometry(office, robot)) {}

DoorDetector::DoorDetector(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
                           DetectorConfig config, DoorGeometry geometry)
    : config_(config), geometry_(geometry) {
  // OpenCV's own worker threads (TBB) cost more than they buy on 19,200-pixel frames, and they
  // compete with the lab's workers for the cores: OpenCV runs on the calling thread. (Process-wide;
  // every OpenCV call of officebot is per frame or per figure.)
  cv::setNumThreads(0);
  for (const auto& room : office.rooms) {
    double h = 0, s = 0, v = 0;
    rgb_to_hsv(room.colour.r, room.colour.g, room.colour.b, h, s, v);
    room_ids_.push_back(room.id);
    hues_.push_back(h);
  }
  focal_px_per_width_ = 0.5 / std::tan(0.5 * intrinsics.horizontal_fov);

  const DetectorConfig& c = config_;
  std::vector<ClassBand> frame, floor;
  for (double hue : hues_) frame.push_back(hue_band(hue, c.hue_tolerance, c.door_saturation, 1.0, c.door_value, 1.0));
  // Black: every colour here; the frame's own thresholds (detect: dark, grey) keep the black ones.
  closed_class_ = frame.size();
  frame.push_back(any_hue(0, 255, 0, 255));
  person_class_ = frame.size();
  frame.push_back(hue_band(c.person_hue, c.person_hue_tolerance, c.person_saturation_min, c.person_saturation_max,
                           c.person_value, 1.0));
  // The lamps: one band around the first lamp body's hue (the office's lamps share a material).
  for (const auto& part : office.parts) {
    if (part.role != world::PartRole::Lamp) continue;
    const double z = part.bounds.min().z();
    if (!lamp_class_ || z < lamp_underside_) lamp_underside_ = z;
    if (lamp_class_) continue;
    const Eigen::Vector3f size = part.bounds.sizes();
    lamp_half_depth_ = 0.5 * std::min(size.x(), size.y());
    double h = 0, s = 0, v = 0;
    rgb_to_hsv(part.colour.r, part.colour.g, part.colour.b, h, s, v);
    if (s < c.lamp_saturation) break;
    lamp_class_index_ = frame.size();
    frame.push_back(hue_band(h, c.hue_tolerance, c.lamp_saturation, std::max(c.lamp_saturation, c.door_saturation - 1.0 / 255),
                             c.lamp_value, 1.0));
    lamp_class_ = true;
  }
  floor.push_back(any_hue(0, c.grey_saturation * 255, 0.15 * 255, c.grey_value_max * 255));
  for (double hue : hues_) {
    floor.push_back(hue_band(hue, c.hue_tolerance, c.floor_saturation_min, c.floor_saturation_max, 0.3, 1.0));
  }
  frame_tables_ = make_tables(frame);
  floor_tables_ = make_tables(floor);
  door_bits_.assign(frame_tables_.size(), 0);
  for (std::size_t k = 0; k < hues_.size(); ++k) door_bits_[k / 8] |= static_cast<std::uint8_t>(1u << (k % 8));
  planes_ = colour_planes(frame_tables_, floor_tables_);
}

namespace {

// The bits of `table`'s classes for each pixel of `hsv` (8-bit HSV, 3 channels) into `bits`.
void hsv_class_bits(const cv::Mat& hsv, const std::array<std::uint8_t, 256 * 3>& table, cv::Mat& looked_up,
                    cv::Mat (&channels)[3], cv::Mat& bits) {
  const cv::Mat lut(1, 256, CV_8UC3, const_cast<std::uint8_t*>(table.data()));
  cv::LUT(hsv, lut, looked_up);
  cv::split(looked_up, channels);
  cv::bitwise_and(channels[0], channels[1], bits);
  cv::bitwise_and(bits, channels[2], bits);
}

}  // namespace

// One plane per class table (the frame tables', then the floor tables'), 2^24 entries each
// (index r << 16 | g << 8 | b), filled a slab of one red value (65,536 colours) at a time, the
// first time a frame shows that red value (a slab takes about a millisecond; a short run needs a
// fraction of them). Each slab is written once (its once_flag: threads fill different slabs at the
// same time) and published by its flag (release); a reader sees the flag (acquire) before it reads
// the slab.
class DoorDetector::ColourPlanes {
 public:
  explicit ColourPlanes(std::vector<std::array<std::uint8_t, 256 * 3>> tables) : tables_(std::move(tables)) {
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      plane_.emplace_back(new std::uint8_t[std::size_t{1} << 24]);  // untouched until a slab is filled
    }
  }
  [[nodiscard]] const std::uint8_t* plane(std::size_t t) const { return plane_[t].get(); }
  [[nodiscard]] const std::vector<std::array<std::uint8_t, 256 * 3>>& tables() const { return tables_; }

  // Whether the slab of red value r is filled; fill(r) fills it (once, whoever asks first).
  [[nodiscard]] bool ready(std::uint8_t r) const { return filled_[r].load(std::memory_order_acquire); }
  void fill(std::uint8_t r) {
    std::call_once(once_[r], [&] {
      fill_slab(r);
      filled_[r].store(true, std::memory_order_release);
    });
  }

 private:
  // The slab of red value r through cv::cvtColor and each table.
  void fill_slab(int r) {
    cv::Mat rgb(256, 256, CV_8UC3), hsv, looked_up, channels[3], bits;
    for (int g = 0; g < 256; ++g) {
      std::uint8_t* p = rgb.ptr<std::uint8_t>(g);
      for (int b = 0; b < 256; ++b) {
        p[3 * b] = static_cast<std::uint8_t>(r);
        p[3 * b + 1] = static_cast<std::uint8_t>(g);
        p[3 * b + 2] = static_cast<std::uint8_t>(b);
      }
    }
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      hsv_class_bits(hsv, tables_[t], looked_up, channels, bits);
      std::copy(bits.ptr<std::uint8_t>(), bits.ptr<std::uint8_t>() + bits.total(), plane_[t].get() + (std::size_t(r) << 16));
    }
  }

  std::vector<std::array<std::uint8_t, 256 * 3>> tables_;
  std::vector<std::unique_ptr<std::uint8_t[]>> plane_;
  std::array<std::atomic<bool>, 256> filled_{};
  std::array<std::once_flag, 256> once_;
};

std::shared_ptr<DoorDetector::ColourPlanes> DoorDetector::colour_planes(const std::vector<ClassTable>& frame,
                                                                        const std::vector<ClassTable>& floor) {
  std::vector<std::array<std::uint8_t, 256 * 3>> tables;
  for (const auto* set : {&frame, &floor}) {
    for (const ClassTable& t : *set) tables.push_back(t.lut);
  }
  // The process keeps the planes of the last few table sets (a lab worker makes a detector per
  // trial, mostly with the same perception file; 16 MB of address space a plane, resident only
  // where slabs were filled).
  constexpr std::size_t kKept = 4;
  static std::mutex mutex;
  static std::list<std::shared_ptr<ColourPlanes>> kept;
  const std::lock_guard lock(mutex);
  for (auto it = kept.begin(); it != kept.end(); ++it) {
    if ((*it)->tables() == tables) {
      kept.splice(kept.begin(), kept, it);
      return kept.front();
    }
  }
  kept.push_front(std::make_shared<ColourPlanes>(std::move(tables)));
  if (kept.size() > kKept) kept.pop_back();
  return kept.front();
}

namespace {

// Per-thread buffers of one frame's classification (sized once, reused).
struct Scratch {
  cv::Mat bits, mask, labels, stats, centroids, hist, floor_strip;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Classifies `rgb` by plane t (one class table's bits of every colour) into s.bits (bit c: class
// c) and counts each class's pixels. With `fill`, the slabs of the red values it meets are filled
// first where they are not yet.
// Which pixels are grey enough for black: chroma (max - min of R, G, B) at most saturation x max,
// or any chroma at most any_value (near black, a hue is noise).
struct GreyTest {
  int bit = 0;        ///< the closed class's bit in this table (0: none)
  int any_value = 0;  ///< levels
  int s256 = 0;       ///< black_saturation x 256
  [[nodiscard]] bool grey(int mx, int mn) const { return mx <= any_value || (mx - mn) * 256 <= s256 * mx; }
};

// With `keep` (256 entries), a pixel keeps only the bits keep[its value] (value: the largest of R, G, B):
// the frame's brightness thresholds; and the closed class's bit only where it is grey.
void classify(const cv::Mat& rgb, DoorDetector::ColourPlanes& planes, std::size_t t, bool fill, int classes,
              Scratch& s, std::array<int, 8>& count, const std::uint8_t* keep = nullptr, GreyTest grey = {}) {
  s.bits.create(rgb.rows, rgb.cols, CV_8UC1);
  const std::uint8_t* bits_of = planes.plane(t);
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
    std::uint8_t* b = s.bits.ptr<std::uint8_t>(y);
    if (keep == nullptr) {
      for (int x = 0; x < rgb.cols; ++x, p += 3) {
        if (fill && !planes.ready(p[0])) planes.fill(p[0]);
        b[x] = bits_of[(std::size_t{p[0]} << 16) | (std::size_t{p[1]} << 8) | p[2]];
      }
    } else {
      for (int x = 0; x < rgb.cols; ++x, p += 3) {
        if (fill && !planes.ready(p[0])) planes.fill(p[0]);
        const int mx = std::max({p[0], p[1], p[2]});
        std::uint8_t k = keep[mx];
        if ((k & grey.bit) != 0 && !grey.grey(mx, std::min({p[0], p[1], p[2]}))) k = static_cast<std::uint8_t>(k & ~grey.bit);
        b[x] = bits_of[(std::size_t{p[0]} << 16) | (std::size_t{p[1]} << 8) | p[2]] & k;
      }
    }
  }
  const int size = 256;
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  const int channel = 0;
  cv::calcHist(&s.bits, 1, &channel, cv::Mat(), s.hist, 1, &size, ranges);
  count.fill(0);
  for (int v = 1; v < 256; ++v) {
    const int n = static_cast<int>(s.hist.at<float>(v));
    if (n == 0) continue;
    for (int c = 0; c < classes; ++c) {
      if (v & (1 << c)) count[static_cast<std::size_t>(c)] += n;
    }
  }
}

struct Blob {
  int area = 0;
  cv::Rect box;
  double cx = 0;
  int label = 0;
  int bottom_left = 0, bottom_right = 0;  ///< lowest row (exclusive) in the box's outer columns
};

// The lowest row (exclusive) of `label` within columns [c0, c1) of the box.
int lowest_row(const cv::Mat& labels, const cv::Rect& box, int label, int c0, int c1) {
  for (int y = box.y + box.height - 1; y >= box.y; --y) {
    const int* row = labels.ptr<int>(y);
    for (int x = c0; x < c1; ++x) {
      if (row[x] == label) return y + 1;
    }
  }
  return box.y + box.height;
}

// The largest 8-connected blob of class bit `bit` in s.bits. The labelling runs on the bounding
// box of the class's pixels only: the same blobs, in the same raster order, with the centroid
// rebuilt from OpenCV's integer column sum so it equals a whole-frame labelling's to the bit.
Blob largest_blob(Scratch& s, int bit) {
  cv::bitwise_and(s.bits, cv::Scalar(bit), s.mask);
  const cv::Rect roi = cv::boundingRect(s.mask);
  if (roi.area() == 0) return {};
  const int n = cv::connectedComponentsWithStats(s.mask(roi), s.labels, s.stats, s.centroids, 8, CV_32S);
  Blob best;
  cv::Rect local;
  for (int i = 1; i < n; ++i) {
    const int area = s.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best.area) {
      best.area = area;
      local = cv::Rect(s.stats.at<int>(i, cv::CC_STAT_LEFT), s.stats.at<int>(i, cv::CC_STAT_TOP),
                       s.stats.at<int>(i, cv::CC_STAT_WIDTH), s.stats.at<int>(i, cv::CC_STAT_HEIGHT));
      const auto column_sum = static_cast<long long>(std::llround(s.centroids.at<double>(i, 0) * area));
      best.cx = static_cast<double>(column_sum + static_cast<long long>(area) * roi.x) / area;
      best.label = i;
    }
  }
  if (best.area > 0) {
    best.box = local + roi.tl();
    // The outer tenth of the box's columns (at least one) on each side.
    const int k = std::max(1, local.width / 10);
    best.bottom_left = roi.y + lowest_row(s.labels, local, best.label, local.x, local.x + k);
    best.bottom_right = roi.y + lowest_row(s.labels, local, best.label, local.x + local.width - k, local.x + local.width);
  }
  return best;
}

// The frame's brightness thresholds in 8-bit levels (issue 18): its reference brightness (the
// brightness_percentile quantile of the pixels' value), the floor of door colours and the ceiling of black.
struct FrameLevels {
  double reference = 0, door_floor = 0, black_ceiling = 0;
};

GreyTest grey_test(const DetectorConfig& c, int bit) {
  return {bit, static_cast<int>(std::lround(c.black_any_value * 255.0)), static_cast<int>(std::lround(c.black_saturation * 256.0))};
}

FrameLevels frame_levels(const cv::Mat& rgb, const DetectorConfig& c) {
  // The values of all pixels, and of the grey ones (grey_test).
  std::array<int, 256> hist{}, grey{};
  const GreyTest test = grey_test(c, 0);
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x, p += 3) {
      const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
      ++hist[static_cast<std::size_t>(mx)];
      if (test.grey(mx, mn)) ++grey[static_cast<std::size_t>(mx)];
    }
  }
  const int n = rgb.rows * rgb.cols;
  const int rank = std::clamp(static_cast<int>(std::ceil(c.brightness_percentile * n)), 1, n);
  int v = 0;
  for (int acc = 0; v < 255; ++v) {
    acc += hist[static_cast<std::size_t>(v)];
    if (acc >= rank) break;
  }
  FrameLevels l;
  l.reference = std::max(v, 1);
  l.door_floor = std::max(c.door_value * 255.0, c.door_value_relative * l.reference);
  // Black: the grey values below the widest gap in the grey histogram up to the cap (black_value,
  // black_relative of the reference; a gap running on past the cap counts whole). Black material
  // renders near 0 under any light and a highlight spreads it upwards; what is lit (a floor in a
  // headlight's shade included) lies above a gap. When the widest gap starts at 0, nothing is black.
  const int cap = static_cast<int>(std::floor(std::min(c.black_value * 255.0, c.black_relative * l.reference)));
  int best_start = 0, best_length = -1;
  for (int b = 0; b <= cap;) {
    if (grey[static_cast<std::size_t>(b)] > 0) {
      ++b;
      continue;
    }
    int e = b;
    while (e < 256 && grey[static_cast<std::size_t>(e)] == 0) ++e;
    if (e - b > best_length) {
      best_start = b;
      best_length = e - b;
    }
    b = e;
  }
  l.black_ceiling = best_length < 0 ? cap : best_start - 1;
  return l;
}

// The bits a pixel of each value keeps in frame table t: door colours below the frame's floor lose
// their door bits, pixels above the frame's black lose the closed bit.
void keep_bits(const FrameLevels& l, std::uint8_t door_bits, int closed_bit, std::array<std::uint8_t, 256>& keep) {
  for (int v = 0; v < 256; ++v) {
    unsigned k = 0xFF;
    if (v < l.door_floor) k &= ~unsigned{door_bits};
    if (closed_bit != 0 && v > l.black_ceiling) k &= ~static_cast<unsigned>(closed_bit);
    keep[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(k);
  }
}

// Closed doors among the dark regions of class bit `bit` in s.bits (DetectorConfig's closed-door
// test), largest first. `f`: focal length in pixels.
//
// With the scene's geometry, a door is a run of a region's columns that cross the horizon (a door
// stands on the floor and reaches above the camera; a black sky above the walls does not reach down
// to the horizon, a dark floor not up to it). Its top is the region's top in those columns, or, where
// the region goes on beside the run above the horizon (a black sky joined to a black frame that
// reaches the walls' top), the sky's lower edge beside it: the top of the wall that bounds the door.
// The top must lie at a door frame's height for the distance the foot gives (or the other way
// round), the width fit a doorway at that distance, and the box above the horizon be closed_fill full.
std::vector<ClosedDoorSighting> closed_doors(Scratch& s, int bit, int min_area, const DetectorConfig& c,
                                             const DoorGeometry& g, double f) {
  std::vector<ClosedDoorSighting> out;
  cv::bitwise_and(s.bits, cv::Scalar(bit), s.mask);
  const cv::Rect roi = cv::boundingRect(s.mask);
  if (roi.area() < min_area) return out;
  const int n = cv::connectedComponentsWithStats(s.mask(roi), s.labels, s.stats, s.centroids, 8, CV_32S);
  const double W = s.bits.cols, H = s.bits.rows, cy = 0.5 * H;
  const bool geometry = g.camera_height > 0 && g.frame_height_max > g.camera_height;
  const double hc = g.camera_height, pitch = g.camera_pitch;
  // Rows are pixel edges (0 = the image's top edge): the row where a point at height z and
  // horizontal distance d appears, and the elevation of a row's line of sight.
  const auto row_of = [&](double z, double d) { return cy - f * std::tan(std::atan2(z - hc, d) - pitch); };
  const auto elevation = [&](double v) { return std::atan((cy - v) / f) + pitch; };
  const double horizon = geometry ? cy + f * std::tan(pitch) : H;
  const double z_lo = c.closed_top_min * g.frame_height_min, z_hi = g.frame_height_max;
  const double m = c.closed_horizon_margin;
  // Per column of a region's box: its first and last row (pixel rows, -1: none).
  std::vector<int> first, last;
  for (int i = 1; i < n; ++i) {
    const int area = s.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    const cv::Rect local(s.stats.at<int>(i, cv::CC_STAT_LEFT), s.stats.at<int>(i, cv::CC_STAT_TOP),
                         s.stats.at<int>(i, cv::CC_STAT_WIDTH), s.stats.at<int>(i, cv::CC_STAT_HEIGHT));
    first.assign(static_cast<std::size_t>(local.width), -1);
    last.assign(static_cast<std::size_t>(local.width), -1);
    for (int y = local.y; y < local.y + local.height; ++y) {
      const int* row = s.labels.ptr<int>(y);
      for (int x = 0; x < local.width; ++x) {
        if (row[local.x + x] != i) continue;
        auto& f0 = first[static_cast<std::size_t>(x)];
        if (f0 < 0) f0 = y + roi.y;
        last[static_cast<std::size_t>(x)] = y + roi.y;
      }
    }
    // The runs of columns that cross the horizon (without geometry: the whole region).
    const auto crosses = [&](int x) {
      const auto k = static_cast<std::size_t>(x);
      return first[k] >= 0 && (!geometry || (first[k] < horizon - m && last[k] + 1 > horizon + m));
    };
    for (int x0 = 0; x0 < local.width;) {
      if (!crosses(x0)) {
        ++x0;
        continue;
      }
      // A run goes on over up to closed_merge_gap columns that do not cross (a highlight, a post's
      // edge seen obliquely): one door is not two.
      int x1 = x0;
      for (;;) {
        while (x1 < local.width && crosses(x1)) ++x1;
        int next = x1;
        while (next < local.width && next - x1 < c.closed_merge_gap && !crosses(next)) ++next;
        if (next >= local.width || next - x1 >= c.closed_merge_gap || !crosses(next)) break;
        x1 = next;
      }
      const int run0 = x0, run1 = x1;
      x0 = x1;
      // The run's box (image columns [bx0, bx1)).
      const int bx0 = local.x + roi.x + run0, bx1 = local.x + roi.x + run1;
      int top = static_cast<int>(H), bottom = 0;
      for (int x = run0; x < run1; ++x) {
        top = std::min(top, first[static_cast<std::size_t>(x)]);
        bottom = std::max(bottom, last[static_cast<std::size_t>(x)] + 1);
      }
      // Joined beside the run to a region above the horizon (a black sky): its lower edge there is
      // the top of the wall beside the door.
      double beside = 0;
      int sides = 0;
      for (const int x : {run0 - 1, run1}) {
        if (x < 0 || x >= local.width || first[static_cast<std::size_t>(x)] < 0) continue;
        if (last[static_cast<std::size_t>(x)] + 1 <= horizon) {
          beside += last[static_cast<std::size_t>(x)] + 1;
          ++sides;
        }
      }
      // The geometric test for a top edge (cut: at the image's top): the distance it gives and the
      // nearest the door can be, or nothing.
      const bool cut_bottom = bottom >= H, cut_side = bx0 == 0 || bx1 >= W;
      const int width = bx1 - bx0;
      struct Fit {
        double distance = 0, nearest = 0;
      };
      const auto fit = [&](int edge, bool cut_top) -> std::optional<Fit> {
        const int height = bottom - edge;
        const double tol = c.closed_row_tolerance + c.closed_row_slack * height;
        if (height <= 0 || !(edge < horizon - m)) return std::nullopt;
        Fit r;
        if (!cut_top) {
          // The top edge at a frame's height: the distances that gives; the farthest door's floor
          // line must be reached (below it: a dark floor in front of the door, allowed).
          const double t = std::tan(elevation(edge));
          if (t <= 0) return std::nullopt;
          r.distance = (z_hi - hc) / t;
          r.nearest = z_lo > hc ? (z_lo - hc) / t : 0;
          if (!cut_bottom && bottom < row_of(0, r.distance) - tol) return std::nullopt;
          // Cut at the bottom: the nearest such door's foot lies below the image.
          if (cut_bottom && row_of(0, r.nearest) < H - tol) return std::nullopt;
        } else if (!cut_bottom) {
          // Cut at the top: the door's distance from its foot; a door that far reaches above the image.
          const double t = std::tan(elevation(bottom));
          if (t >= 0) return std::nullopt;
          r.distance = r.nearest = -hc / t;
          if (row_of(z_hi, r.distance) > tol) return std::nullopt;
        }
        if (g.door_width_max > 0 && r.nearest > 0 && !cut_side &&
            width > c.closed_width_slack * c.closed_frame_width * g.door_width_max * f / r.nearest + c.closed_row_tolerance)
          return std::nullopt;
        return r;
      };
      double distance = 0;
      int r1 = bottom;  // the rows read for fill and bearing: [top, r1)
      if (geometry) {
        // The run's own top first; joined beside it to a sky, the sky's lower edge.
        std::optional<Fit> r = fit(top, top <= 0);
        if (!r && sides > 0) {
          top = std::max(top, static_cast<int>(std::lround(beside / sides)));
          r = fit(top, false);
        }
        if (!r) continue;
        distance = r->distance;
        r1 = std::clamp(static_cast<int>(std::floor(horizon)), top + 1, bottom);
      }
      const int height = bottom - top;
      // Fill and bearing over the run's rows [top, r1); its area over [top, bottom).
      long long count = 0, column_sum = 0, pixels = 0;
      for (int y = top; y < bottom; ++y) {
        const int* row = s.labels.ptr<int>(y - roi.y);
        for (int x = bx0; x < bx1; ++x) {
          if (row[x - roi.x] != i) continue;
          ++pixels;
          if (y < r1) {
            ++count;
            column_sum += x;
          }
        }
      }
      const double cells = static_cast<double>(width) * (r1 - top);
      if (count == 0 || count < c.closed_fill * cells) continue;
      const double cx = static_cast<double>(column_sum) / static_cast<double>(count);
      ClosedDoorSighting d;
      d.bearing = std::atan2(0.5 * W - (cx + 0.5), f);
      d.width = width / W;
      d.height = height / H;
      d.area = static_cast<int>(pixels);
      d.left = bx0 / W;
      d.right = bx1 / W;
      d.top = top / H;
      d.bottom = bottom / H;
      d.distance = distance;
      out.push_back(d);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.area > b.area; });
  return out;
}

}  // namespace

void DoorDetector::prepare() const {
  for (int r = 0; r < 256; ++r) planes_->fill(static_cast<std::uint8_t>(r));
}

Findings DoorDetector::detect(const Image& frame) const {
  Findings out;
  if (frame.empty()) return out;
  Scratch& s = scratch();
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  const double w = frame.width, h = frame.height;
  const int min_area = std::max(1, static_cast<int>(config_.min_area * w * h));
  // Bearing of a column: positive to the left of the optical axis.
  const auto bearing = [&](double cx) { return std::atan2(0.5 - (cx + 0.5) / w, focal_px_per_width_); };

  // Doors: each room's colour, then black, then people. A class with fewer pixels than the
  // smallest blob cannot hold one: its blobs are not sought.
  const std::size_t rooms = room_ids_.size();
  const std::size_t person = person_class_, lamp = lamp_class_ ? lamp_class_index_ : frame_tables_.size() * 8;
  const int min_person = std::max(min_area, static_cast<int>(config_.person_min_area * w * h));
  std::array<int, 8> count{};
  // The frame's own brightness thresholds (doors' floor, black's ceiling).
  const FrameLevels levels = frame_levels(rgb, config_);
  std::array<std::uint8_t, 256> keep{};
  for (std::size_t t = 0; t < frame_tables_.size(); ++t) {
    const ClassTable& table = frame_tables_[t];
    const int closed_bit = closed_class_ / 8 == t ? 1 << (closed_class_ % 8) : 0;
    keep_bits(levels, door_bits_[t], closed_bit, keep);
    classify(rgb, *planes_, t, t == 0, table.classes, s, count, keep.data(), grey_test(config_, closed_bit));  // the first fills what the frame needs
    for (int c = 0; c < table.classes; ++c) {
      const std::size_t k = t * 8 + static_cast<std::size_t>(c);
      if (count[static_cast<std::size_t>(c)] < min_area) continue;
      if (k == lamp) continue;  // the lamps: below
      if (k == person && count[static_cast<std::size_t>(c)] < min_person) continue;
      if (k == closed_class_) {
        out.closed = closed_doors(s, 1 << c, min_area, config_, geometry_, focal_px_per_width_ * w);
        continue;
      }
      const Blob b = largest_blob(s, 1 << c);
      if (b.area < (k == person ? min_person : min_area)) continue;
      if (k == person) {
        out.person = PersonSighting{bearing(b.cx), b.box.x / w, (b.box.x + b.box.width) / w, (b.box.y + b.box.height) / h, b.area};
      } else if (k < rooms) {
        out.doors.push_back({room_ids_[k], bearing(b.cx), b.box.width / w, b.box.height / h, b.area,
                             (b.box.y + b.box.height) / h, b.box.x / w, (b.box.x + b.box.width) / w, b.bottom_left / h,
                             b.bottom_right / h});
      }
    }
  }
  // A lamp body: its class's largest blob in the top lamp_strip of the image (no floor there).
  // (Not sought when the class has fewer pixels than the smallest blob, as for the doors.)
  // The lamps are the last class, so s.bits still holds their table's bits.
  if (lamp_class_ && count[lamp % 8] >= min_area) {
    const std::size_t k = lamp;
    const int rows = std::clamp(static_cast<int>(config_.lamp_strip * h), 1, frame.height);
    s.bits.rowRange(rows, frame.height).setTo(0);
    const Blob b = largest_blob(s, 1 << (k % 8));
    if (b.area >= min_area) {
      const cv::Scalar mean = cv::mean(rgb(b.box), s.mask(b.box));  // s.mask: the lamp class's pixels
      const bool lit = std::max({mean[0], mean[1], mean[2]}) >= config_.lamp_lit * 255.0;
      out.lamp = LampSighting{bearing(b.cx), (b.box.y + b.box.height) / h, b.box.y / h, b.box.x / w,
                              (b.box.x + b.box.width) / w, b.area, lamp_underside_, lamp_half_depth_, lit};
    }
  }
  // The floor just ahead: the bottom strip's majority class (grey corridor first, then rooms).
  {
    const int rows = std::max(1, static_cast<int>(config_.floor_strip * h));
    // Averaged over floor_cell x floor_cell pixels (replicated at the frame's edges): a read
    // noise of sigma levels per channel falls to sigma / floor_cell, while a floor of one colour
    // keeps its colour to the level.
    cv::Mat strip = rgb.rowRange(frame.height - rows, frame.height);
    if (config_.floor_cell > 1) {
      cv::blur(strip, s.floor_strip, cv::Size(config_.floor_cell, config_.floor_cell), cv::Point(-1, -1),
               cv::BORDER_REPLICATE);
      strip = s.floor_strip;
    }
    const double total = static_cast<double>(strip.total());
    int best_room = -1;
    double best_share = config_.floor_majority;
    for (std::size_t t = 0; t < floor_tables_.size(); ++t) {
      const ClassTable& table = floor_tables_[t];
      classify(strip, *planes_, frame_tables_.size() + t, config_.floor_cell > 1, table.classes, s, count);  // averaged colours: fill their slabs
      if (t == 0 && count[0] > 0) {
        // The corridor's grey in the strip: its share, and the bearing of its pixels' mean column.
        double sx = 0;
        for (int y = 0; y < s.bits.rows; ++y) {
          const std::uint8_t* b = s.bits.ptr<std::uint8_t>(y);
          for (int x = 0; x < s.bits.cols; ++x) {
            if ((b[x] & 1) != 0) sx += x;
          }
        }
        out.corridor_share = count[0] / total;
        out.corridor_bearing = std::atan2(0.5 - (sx / count[0] + 0.5) / w, focal_px_per_width_);
      }
      for (int c = 0; c < table.classes; ++c) {
        const std::size_t k = t * 8 + static_cast<std::size_t>(c);
        const double share = count[static_cast<std::size_t>(c)] / total;
        if (share >= best_share) {
          best_share = share;
          best_room = k == 0 ? 0 : room_ids_[k - 1];
        }
      }
    }
    out.floor_room = best_room;
  }
  return out;
}

std::vector<std::uint8_t> DoorDetector::mask(const Image& frame, PixelClass what, int room) const {
  std::size_t k = 0;
  if (what == PixelClass::Door || what == PixelClass::RoomFloor) {
    const auto it = std::find(room_ids_.begin(), room_ids_.end(), room);
    if (it == room_ids_.end()) throw std::invalid_argument("no room " + std::to_string(room) + " in the detector's office");
    k = static_cast<std::size_t>(it - room_ids_.begin()) + (what == PixelClass::RoomFloor ? 1 : 0);
  } else if (what == PixelClass::Closed) {
    k = closed_class_;
  } else if (what == PixelClass::Lamp) {
    if (!lamp_class_) throw std::invalid_argument("the detector's office has no lamp colour to look for");
    k = lamp_class_index_;
  } else if (what == PixelClass::Person) {
    k = person_class_;
  }
  const bool floor = what == PixelClass::CorridorFloor || what == PixelClass::RoomFloor;
  const std::size_t t = (floor ? frame_tables_.size() : 0) + k / 8;
  const ClassTable& table = (floor ? floor_tables_ : frame_tables_)[k / 8];
  Scratch s;
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  std::array<int, 8> count{};
  std::array<std::uint8_t, 256> keep{};
  if (!floor) keep_bits(frame_levels(rgb, config_), door_bits_[k / 8], closed_class_ / 8 == k / 8 ? 1 << (closed_class_ % 8) : 0, keep);
  classify(rgb, *planes_, t, true, table.classes, s, count, floor ? nullptr : keep.data(),
           grey_test(config_, !floor && closed_class_ / 8 == k / 8 ? 1 << (closed_class_ % 8) : 0));
  std::vector<std::uint8_t> out(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
  cv::Mat m(frame.height, frame.width, CV_8UC1, out.data());
  cv::bitwise_and(s.bits, cv::Scalar(1 << (k % 8)), s.mask);
  cv::compare(s.mask, cv::Scalar(0), m, cv::CMP_NE);  // writes into `out` (same size and type)
  return out;
}

}  // namespace officebot::perception
