#pragma once
// Shared by the render tests: the built-in office, tiny offices written inline, camera poses,
// and colour arithmetic (HSV as OpenCV defines it, hue in degrees).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/core/image.hpp"
#include "officebot/world/office.hpp"
#include "support/paths.hpp"

namespace officebot::test {

/// The built-in office, loaded once per test process.
inline const world::OfficeModel& builtin_office() {
  static const world::OfficeModel office = world::load_office(asset("office/office.yaml"));
  return office;
}

/// A box as generate_office.py writes one: six faces, counter-clockwise seen from outside,
/// one normal per face.
inline world::MeshPart box_part(const std::string& node, world::PartRole role, int owner, world::Rgb colour,
                                const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  world::MeshPart part;
  part.node = node;
  part.role = role;
  part.owner = owner;
  part.colour = colour;
  auto quad = [&](Eigen::Vector3f a, Eigen::Vector3f b, Eigen::Vector3f c, Eigen::Vector3f d, Eigen::Vector3f n) {
    const auto base = static_cast<std::uint32_t>(part.positions.size());
    for (const auto& p : {a, b, c, d}) {
      part.positions.push_back(p);
      part.normals.push_back(n);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) part.indices.push_back(base + i);
  };
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  using V = Eigen::Vector3f;
  quad(V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1), V(0, 0, 1));
  quad(V(x0, y1, z0), V(x1, y1, z0), V(x1, y0, z0), V(x0, y0, z0), V(0, 0, -1));
  quad(V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1), V(0, -1, 0));
  quad(V(x1, y1, z0), V(x0, y1, z0), V(x0, y1, z1), V(x1, y1, z1), V(0, 1, 0));
  quad(V(x0, y1, z0), V(x0, y0, z0), V(x0, y0, z1), V(x0, y1, z1), V(-1, 0, 0));
  quad(V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), V(x1, y0, z1), V(1, 0, 0));
  part.bounds = Eigen::AlignedBox3f(lo, hi);
  return part;
}

/// A 1 x 1 m floor (z = 0) facing up.
inline world::MeshPart floor_part(world::Rgb colour, float size = 1.0f) {
  world::MeshPart part;
  part.node = "floor";
  part.colour = colour;
  part.positions = {{0, 0, 0}, {size, 0, 0}, {size, size, 0}, {0, size, 0}};
  part.normals.assign(4, Eigen::Vector3f::UnitZ());
  part.indices = {0, 1, 2, 0, 2, 3};
  part.bounds = Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f(size, size, 0));
  return part;
}

inline void finish(world::OfficeModel& office) {
  office.bounds.setEmpty();
  for (const auto& p : office.parts)
    for (const auto& v : p.positions) office.bounds.extend(v);
}

/// Pose of a camera at `eye` looking horizontally along `forward` (x, y), z up.
inline Eigen::Isometry3d camera_pose(const Eigen::Vector3d& eye, const Eigen::Vector2d& forward) {
  const Eigen::Vector3d x = Eigen::Vector3d(forward.x(), forward.y(), 0).normalized();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = eye;
  return pose;
}

/// Pose of a camera at `eye` looking straight down, image up = north (+y).
inline Eigen::Isometry3d camera_looking_down(const Eigen::Vector3d& eye) {
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();  // optical axis down
  r.col(2) = Eigen::Vector3d::UnitY();   // image up: north
  r.col(1) = r.col(2).cross(r.col(0));   // left: west
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = eye;
  return pose;
}

struct Hsv {
  double h = 0;  // degrees [0, 360)
  double s = 0;  // [0, 1]
  double v = 0;  // [0, 1]
};

inline Hsv hsv(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  Hsv out;
  out.v = mx;
  out.s = mx > 0 ? d / mx : 0;
  if (d > 0) {
    if (mx == r)
      out.h = 60.0 * std::fmod((g - b) / d + 6.0, 6.0);
    else if (mx == g)
      out.h = 60.0 * ((b - r) / d + 2.0);
    else
      out.h = 60.0 * ((r - g) / d + 4.0);
  }
  return out;
}
inline Hsv hsv(const world::Rgb& c) { return hsv(c.r, c.g, c.b); }
inline Hsv hsv(const std::uint8_t* p) { return hsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0); }

/// Smallest angle between two hues, degrees.
inline double hue_distance(double a, double b) {
  const double d = std::fabs(std::fmod(a - b + 720.0, 360.0));
  return std::min(d, 360.0 - d);
}

/// Mean hue of the saturated pixels around the most common saturated hue (10-degree bins), and
/// the fraction of the image's pixels that are saturated (S > 0.5, V > 0.15).
struct DominantHue {
  double hue = 0;
  double saturated_fraction = 0;
};
inline DominantHue dominant_saturated_hue(const Image& image) {
  std::array<int, 36> bins{};
  std::vector<double> hues;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Hsv c = hsv(image.at(x, y));
      if (c.s > 0.5 && c.v > 0.15) {
        hues.push_back(c.h);
        ++bins[static_cast<std::size_t>(c.h / 10.0) % 36];
      }
    }
  DominantHue out;
  out.saturated_fraction = static_cast<double>(hues.size()) / (image.width * image.height);
  if (hues.empty()) return out;
  const auto peak = static_cast<double>(std::max_element(bins.begin(), bins.end()) - bins.begin()) * 10.0 + 5.0;
  // Circular mean of the hues within 20 degrees of the peak.
  double sx = 0, sy = 0;
  for (double h : hues)
    if (hue_distance(h, peak) <= 20.0) {
      sx += std::cos(h * M_PI / 180.0);
      sy += std::sin(h * M_PI / 180.0);
    }
  out.hue = std::fmod(std::atan2(sy, sx) * 180.0 / M_PI + 360.0, 360.0);
  return out;
}

/// Largest per-channel difference of a pixel from an expected colour (bytes).
inline int channel_error(const std::uint8_t* p, const world::Rgb& expected, float gain = 1.0f) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return std::max({std::abs(p[0] - byte(expected.r * gain)), std::abs(p[1] - byte(expected.g * gain)),
                   std::abs(p[2] - byte(expected.b * gain))});
}

}  // namespace officebot::test
