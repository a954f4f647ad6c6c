#include <cmath>
#include <numbers>

#include "officebot/core/yaml.hpp"
#include "officebot/robot/robot.hpp"

namespace officebot::robot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Table read_table(const YamlDoc& doc, const YAML::Node& map, std::string_view key, double x_scale) {
  const YAML::Node t = doc.child(map, key);
  doc.expect_sequence(t, "[distance, value] pairs");
  if (t.size() < 2) doc.fail(t, "a calibration table needs at least two [distance, value] pairs");
  Table table;
  for (const auto& row : t) {
    const auto v = doc.numbers(row, 2, "a [distance, value] pair");
    if (!table.empty() && v[0] * x_scale <= table.back().first) doc.fail(row, "table distances must increase");
    if (v[0] < 0 || v[1] < 0) doc.fail(row, "table distances and values must not be negative");
    table.emplace_back(v[0] * x_scale, v[1]);
  }
  return table;
}

}  // namespace

double lookup(const Table& table, double x) {
  if (table.empty()) return 0.0;
  if (x <= table.front().first) return table.front().second;
  if (x >= table.back().first) return table.back().second;
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (x <= table[i].first) {
      const auto& [x0, y0] = table[i - 1];
      const auto& [x1, y1] = table[i];
      return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  return table.back().second;
}

namespace {

RobotModel robot_from(const YamlDoc& doc, const std::filesystem::path& yaml_file) {
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "name", "body", "drive", "ir", "light", "gripper", "camera"});
  doc.expect_format("officebot-robot", 1);
  RobotModel m;
  m.name = doc.string_or(root, "name", yaml_file.stem().string());

  const YAML::Node body = doc.child(root, "body");
  doc.expect_map(body, {"radius", "height", "mass"});
  m.radius = doc.number_in(body, "radius", 0.005, 1.0);
  m.height = doc.number_in(body, "height", 0.005, 1.0);
  m.mass = doc.number_in(body, "mass", 0.001, 100.0);

  const YAML::Node drive = doc.child(root, "drive");
  doc.expect_map(drive, {"wheel_radius", "axle_track", "max_wheel_speed", "ticks_per_metre", "slip"});
  m.wheel_radius = doc.number_in(drive, "wheel_radius", 0.001, 1.0);
  m.axle_track = doc.number_in(drive, "axle_track", 0.005, 2.0);
  m.max_wheel_speed = doc.number_in(drive, "max_wheel_speed", 0.1, 1000.0);
  m.ticks_per_metre = doc.number_in(drive, "ticks_per_metre", 1.0, 1e7);
  m.slip = doc.number_in_or(drive, "slip", 0.0, 0.99, 0.0);

  const YAML::Node ir = doc.child(root, "ir");
  doc.expect_map(ir, {"sensors", "height", "calibration_mm", "range", "noise"});
  const YAML::Node sensors = doc.child(ir, "sensors");
  doc.expect_sequence(sensors, "sensor mounts");
  if (sensors.size() != kSensorCount) doc.fail(sensors, "expected exactly 8 sensor mounts");
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const YAML::Node s = sensors[i];
    doc.expect_map(s, {"position_mm", "heading_deg"});
    const auto p = doc.numbers(s, "position_mm", 2);
    m.sensors[i] = {Eigen::Vector2d(p[0], p[1]) / 1000.0, doc.number(s, "heading_deg") * kDeg};
  }
  m.ir_height = doc.number_in(ir, "height", 0.0, 1.0);
  m.ir_table = read_table(doc, ir, "calibration_mm", 0.001);
  m.ir_range = doc.number_in(ir, "range", 0.001, 2.0);
  m.ir_noise = doc.number_in_or(ir, "noise", 0.0, 1.0, 0.01);

  const YAML::Node light = doc.child(root, "light");
  doc.expect_map(light, {"calibration", "exponent", "ambient", "noise"});
  m.light_table = read_table(doc, light, "calibration", 1.0);
  m.light_exponent = doc.number_in_or(light, "exponent", 0.0, 16.0, 1.0);
  m.light_ambient = doc.number_in_or(light, "ambient", 0.0, 1023.0, 5.0);
  m.light_noise = doc.number_in_or(light, "noise", 0.0, 1.0, 0.02);

  const YAML::Node grip = doc.child(root, "gripper");
  doc.expect_map(grip, {"grip_point", "capture_radius", "carry_height"});
  const auto gp = doc.numbers(grip, "grip_point", 2);
  m.grip_point = {gp[0], gp[1]};
  m.capture_radius = doc.number_in(grip, "capture_radius", 0.001, 0.2);
  m.carry_height = doc.number_in_or(grip, "carry_height", 0.0, 0.2, 0.01);

  const YAML::Node cam = doc.child(root, "camera");
  doc.expect_map(cam, {"position", "pitch_deg", "width", "height", "horizontal_fov_deg"});
  const auto cp = doc.numbers(cam, "position", 3);
  const double pitch = doc.number_in_or(cam, "pitch_deg", -89.0, 89.0, 0.0) * kDeg;
  m.camera_mount = Eigen::Translation3d(cp[0], cp[1], cp[2]) * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY());
  m.camera.width = static_cast<int>(doc.number_in(cam, "width", 8, 4096));
  m.camera.height = static_cast<int>(doc.number_in(cam, "height", 8, 4096));
  m.camera.horizontal_fov = doc.number_in(cam, "horizontal_fov_deg", 1.0, 170.0) * kDeg;
  return m;
}

}  // namespace

RobotModel load_robot(const std::filesystem::path& yaml_file) { return robot_from(YamlDoc::load(yaml_file), yaml_file); }

RobotModel parse_robot(const std::string& text, const std::string& name) {
  return robot_from(YamlDoc::parse(text, name), name);
}

}  // namespace officebot::robot
