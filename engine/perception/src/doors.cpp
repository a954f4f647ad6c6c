#include "officebot/perception/doors.hpp"

#include <algorithm>
#include <cmath>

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

DoorDetector::DoorDetector(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
                           DetectorConfig config)
    : config_(config) {
  for (const auto& room : office.rooms) {
    double h = 0, s = 0, v = 0;
    rgb_to_hsv(room.colour.r, room.colour.g, room.colour.b, h, s, v);
    room_ids_.push_back(room.id);
    hues_.push_back(h);
  }
  focal_px_per_width_ = 0.5 / std::tan(0.5 * intrinsics.horizontal_fov);
}

namespace {

// OpenCV's 8-bit HSV: H in [0, 180) (degrees / 2), S and V in [0, 255].
cv::Mat hue_band(const cv::Mat& hsv, double hue, double tol, double s_min, double s_max, double v_min, double v_max) {
  const auto sv = [](double x) { return std::clamp(x * 255.0, 0.0, 255.0); };
  double lo = (hue - tol) / 2.0, hi = (hue + tol) / 2.0;
  cv::Mat mask;
  const cv::Scalar lo_s(0, sv(s_min), sv(v_min)), hi_s(180, sv(s_max), sv(v_max));
  if (lo < 0 || hi >= 180) {
    // The band wraps around red.
    if (lo < 0) lo += 180;
    if (hi >= 180) hi -= 180;
    cv::Mat a, b;
    cv::inRange(hsv, cv::Scalar(lo, lo_s[1], lo_s[2]), cv::Scalar(180, hi_s[1], hi_s[2]), a);
    cv::inRange(hsv, cv::Scalar(0, lo_s[1], lo_s[2]), cv::Scalar(hi, hi_s[1], hi_s[2]), b);
    cv::bitwise_or(a, b, mask);
  } else {
    cv::inRange(hsv, cv::Scalar(lo, lo_s[1], lo_s[2]), cv::Scalar(hi, hi_s[1], hi_s[2]), mask);
  }
  return mask;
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

Blob largest_blob(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  Blob best;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best.area) {
      best.area = area;
      best.box = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
      best.cx = centroids.at<double>(i, 0);
      best.label = i;
    }
  }
  if (best.area > 0) {
    // The outer tenth of the box's columns (at least one) on each side.
    const int k = std::max(1, best.box.width / 10);
    best.bottom_left = lowest_row(labels, best.box, best.label, best.box.x, best.box.x + k);
    best.bottom_right = lowest_row(labels, best.box, best.label, best.box.x + best.box.width - k, best.box.x + best.box.width);
  }
  return best;
}

}  // namespace

Findings DoorDetector::detect(const Image& frame) const {
  Findings out;
  if (frame.empty()) return out;
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const double w = frame.width, h = frame.height;
  const int min_area = std::max(1, static_cast<int>(config_.min_area * w * h));
  // Bearing of a column: positive to the left of the optical axis.
  const auto bearing = [&](double cx) { return std::atan2(0.5 - (cx + 0.5) / w, focal_px_per_width_); };

  for (std::size_t k = 0; k < room_ids_.size(); ++k) {
    const cv::Mat mask = hue_band(hsv, hues_[k], config_.hue_tolerance, config_.door_saturation, 1.0, config_.door_value, 1.0);
    const Blob b = largest_blob(mask);
    if (b.area < min_area) continue;
    out.doors.push_back({room_ids_[k], bearing(b.cx), b.box.width / w, b.box.height / h, b.area, (b.box.y + b.box.height) / h,
                         b.box.x / w, (b.box.x + b.box.width) / w, b.bottom_left / h, b.bottom_right / h});
  }
  {
    cv::Mat black;
    cv::inRange(hsv, cv::Scalar(0, 0, 0), cv::Scalar(180, 255, config_.black_value * 255.0), black);
    const Blob b = largest_blob(black);
    if (b.area >= min_area) out.closed.push_back({bearing(b.cx), b.box.width / w, b.box.height / h, b.area});
  }
  // The floor just ahead: the bottom strip's majority class.
  {
    const int rows = std::max(1, static_cast<int>(config_.floor_strip * h));
    const cv::Mat strip = hsv.rowRange(frame.height - rows, frame.height);
    const double total = static_cast<double>(strip.total());
    cv::Mat grey;
    cv::inRange(strip, cv::Scalar(0, 0, 0.15 * 255), cv::Scalar(180, config_.grey_saturation * 255, config_.grey_value_max * 255), grey);
    int best_room = -1;
    double best_share = config_.floor_majority;
    const double grey_share = cv::countNonZero(grey) / total;
    if (grey_share >= best_share) {
      best_room = 0;
      best_share = grey_share;
    }
    for (std::size_t k = 0; k < room_ids_.size(); ++k) {
      const cv::Mat m = hue_band(strip, hues_[k], config_.hue_tolerance, config_.floor_saturation_min,
                                 config_.floor_saturation_max, 0.3, 1.0);
      const double share = cv::countNonZero(m) / total;
      if (share >= best_share) {
        best_share = share;
        best_room = room_ids_[k];
      }
    }
    out.floor_room = best_room;
  }
  return out;
}

}  // namespace officebot::perception
