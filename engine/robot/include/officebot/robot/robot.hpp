#pragma once
/// \file The Khepera II: its model (loaded from assets/robots/*.yaml) and its body in a World.
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/core/rng.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/world.hpp"

class btCylinderShapeZ;
class btRigidBody;

namespace officebot::robot {

/// A planar pose: metres and radians (heading counter-clockwise from +x).
struct Pose2 {
  double x = 0, y = 0, theta = 0;
};

/// A piecewise-linear calibration table (x ascending); lookup clamps at both ends.
using Table = std::vector<std::pair<double, double>>;
[[nodiscard]] double lookup(const Table& table, double x);

struct SensorMount {
  Eigen::Vector2d position;   ///< metres, robot frame
  double heading = 0;         ///< radians, front = 0, left positive
};

inline constexpr int kSensorCount = 8;
using SensorReadings = std::array<double, kSensorCount>;

/// What was loaded from the robot's file (const during an episode).
struct RobotModel {
  std::string name;
  double radius = 0.035, height = 0.030, mass = 0.080;
  double wheel_radius = 0.0075, axle_track = 0.053, max_wheel_speed = 20.0;  ///< m, m, rad/s
  double ticks_per_metre = 12500, slip = 0.0;
  std::array<SensorMount, kSensorCount> sensors{};
  double ir_height = 0.015;
  Table ir_table;                   ///< distance (m) -> 10-bit value
  double ir_range = 0.10, ir_noise = 0.01;
  Table light_table;                ///< distance (m) -> value
  double light_exponent = 1.0, light_ambient = 5, light_noise = 0.02;
  Eigen::Vector2d grip_point{0.047, 0.0};
  double capture_radius = 0.015, carry_height = 0.010;
  Eigen::Isometry3d camera_mount = Eigen::Isometry3d::Identity();  ///< camera frame in the robot frame
  CameraIntrinsics camera;
};

/// Loads a robot file; bad input throws LoadError with file, line and what was expected.
RobotModel load_robot(const std::filesystem::path& yaml_file);
/// The same from text held in memory; `name` stands for the file in messages.
RobotModel parse_robot(const std::string& text, const std::string& name);

struct GripperState {
  bool arm_down = false;
  bool closed = false;
  int held = -1;                    ///< index of the object held, or -1
  bool object_present = false;      ///< the presence sensor between the fingers
};

/// The robot's body in a World: differential drive through Bullet, sensors by ray tests.
/// Not movable: the World calls back into it before every physics sub-step.
class Robot {
 public:
  Robot(const RobotModel& model, world::World& world, const Pose2& start);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  [[nodiscard]] const RobotModel& model() const { return *model_; }

  /// Wheel angular speeds (rad/s, positive drives forward), clamped to max_wheel_speed.
  void set_wheels(double left, double right);
  [[nodiscard]] std::pair<double, double> wheels() const { return {left_, right_}; }

  /// Where the body really is (from Bullet).
  [[nodiscard]] Pose2 pose() const;
  /// Dead reckoning from the wheel encoders (drifts when the wheels slip or push a wall).
  [[nodiscard]] Pose2 odometry() const { return odometry_; }

  /// IR proximity: 10-bit values through the calibration table, 0 beyond range, with seeded noise.
  [[nodiscard]] SensorReadings read_ir(Rng& noise) const;
  /// Distances (m) the IR rays hit, or +inf: the noise-free geometry behind read_ir.
  [[nodiscard]] SensorReadings ir_distances() const;
  /// Light: per visible light, table(distance) · cos(angle)^exponent, plus ambient and noise.
  [[nodiscard]] SensorReadings read_light(Rng& noise) const;

  void set_arm(bool down);
  /// Closing the gripper holds the object at the grip point, if any; opening releases it there.
  void set_grip(bool closed);
  [[nodiscard]] const GripperState& gripper() const { return gripper_; }

  /// The camera's pose in the office frame (optical axis = its +x).
  [[nodiscard]] Eigen::Isometry3d camera_pose() const;
  /// The grip point in the office frame (floor plane).
  [[nodiscard]] Eigen::Vector2d grip_point_world() const;

  /// After World::step: odometry, the carried object, the presence sensor.
  void after_step();

 private:
  void apply_drive(double dt);
  void carry();
  [[nodiscard]] int object_at_grip() const;

  const RobotModel* model_;
  world::World* world_;
  std::unique_ptr<btCylinderShapeZ> shape_;
  std::unique_ptr<btRigidBody> body_;
  double left_ = 0, right_ = 0;
  double ticks_left_ = 0, ticks_right_ = 0;   ///< encoder counts (fractional part accumulates)
  long seen_left_ = 0, seen_right_ = 0;       ///< whole ticks already integrated into odometry
  Pose2 odometry_;
  GripperState gripper_;
};

}  // namespace officebot::robot
