#include "officebot/robot/robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <btBulletDynamicsCommon.h>

namespace officebot::robot {
namespace {

constexpr double S = world::kBulletPerMetre;
// The body floats this far above the floor: it is held in the plane, so floor friction would
// only fight the drive.
constexpr double kClearance = 0.001;

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

Robot::Robot(const RobotModel& model, world::World& world, const Pose2& start) : model_(&model), world_(&world) {
  shape_ = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(model.radius * S), btScalar(model.radius * S),
                                                        btScalar(0.5 * model.height * S)));
  shape_->setMargin(btScalar(0.002 * S));
  btVector3 inertia(0, 0, 0);
  shape_->calculateLocalInertia(btScalar(model.mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass), nullptr, shape_.get(), inertia);
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(start.theta)),
                                           btVector3(btScalar(start.x * S), btScalar(start.y * S),
                                                     btScalar((0.5 * model.height + kClearance) * S)));
  info.m_friction = 0.05;
  body_ = std::make_unique<btRigidBody>(info);
  // Planar: x, y and yaw only.
  body_->setLinearFactor(btVector3(1, 1, 0));
  body_->setAngularFactor(btVector3(0, 0, 1));
  body_->setActivationState(DISABLE_DEACTIVATION);
  // Continuous collision: a fast robot must not tunnel through a 20 mm wall.
  body_->setCcdMotionThreshold(btScalar(0.25 * model.radius * S));
  body_->setCcdSweptSphereRadius(btScalar(0.8 * model.radius * S));
  world.dynamics().addRigidBody(body_.get(), world::kGroupRobot, ~world::kGroupCarried);
  world.set_pre_substep([this](double dt) { apply_drive(dt); });
  odometry_ = start;
}

Robot::~Robot() {
  world_->set_pre_substep({});
  world_->dynamics().removeRigidBody(body_.get());
}

void Robot::set_wheels(double left, double right) {
  const double m = model_->max_wheel_speed;
  left_ = std::clamp(left, -m, m);
  right_ = std::clamp(right, -m, m);
}

// Differential drive: the wheels' speeds set the body's twist before every sub-step; Bullet
// integrates it and resolves contacts (a wall stops the body, the wheels then slip).
void Robot::apply_drive(double dt) {
  const double r = model_->wheel_radius;
  const double grip = 1.0 - model_->slip;
  const double v = 0.5 * r * (left_ + right_) * grip;
  const double w = r * (right_ - left_) / model_->axle_track * grip;
  const btTransform& t = body_->getWorldTransform();
  const btVector3 fwd = t.getBasis().getColumn(0);
  body_->setLinearVelocity(btVector3(fwd.x(), fwd.y(), 0).normalized() * btScalar(v * S));
  body_->setAngularVelocity(btVector3(0, 0, btScalar(w)));
  ticks_left_ += left_ * r * dt * model_->ticks_per_metre;
  ticks_right_ += right_ * r * dt * model_->ticks_per_metre;
}

Pose2 Robot::pose() const {
  const btTransform& t = body_->getWorldTransform();
  const btVector3 fwd = t.getBasis().getColumn(0);
  return {t.getOrigin().x() / S, t.getOrigin().y() / S, std::atan2(fwd.y(), fwd.x())};
}

SensorReadings Robot::ir_distances() const {
  const Pose2 p = pose();
  const Eigen::Rotation2Dd rot(p.theta);
  SensorReadings out{};
  for (int i = 0; i < kSensorCount; ++i) {
    const auto& s = model_->sensors[i];
    const Eigen::Vector2d origin = Eigen::Vector2d(p.x, p.y) + rot * s.position;
    const Eigen::Vector2d dir(std::cos(p.theta + s.heading), std::sin(p.theta + s.heading));
    const Eigen::Vector3d from(origin.x(), origin.y(), model_->ir_height);
    // A little past the range, so that a surface exactly at the range is seen.
    const Eigen::Vector3d to = from + Eigen::Vector3d(dir.x(), dir.y(), 0) * (model_->ir_range + 1e-3);
    const auto hit = world_->ray(from, to, world::kSensedGroups);
    out[i] = hit && hit->distance <= model_->ir_range + 1e-9 ? hit->distance : std::numeric_limits<double>::infinity();
  }
  return out;
}

SensorReadings Robot::read_ir(Rng& noise) const {
  const SensorReadings d = ir_distances();
  SensorReadings out{};
  for (int i = 0; i < kSensorCount; ++i) {
    if (!std::isfinite(d[i]) || d[i] > model_->ir_range) {
      out[i] = 0.0;
      continue;
    }
    const double clean = lookup(model_->ir_table, d[i]);
    out[i] = std::clamp(std::round(clean * (1.0 + model_->ir_noise * noise.normal())), 0.0, 1023.0);
  }
  return out;
}

SensorReadings Robot::read_light(Rng& noise) const {
  const Pose2 p = pose();
  const Eigen::Rotation2Dd rot(p.theta);
  SensorReadings out;
  out.fill(model_->light_ambient);
  const auto& lights = world_->office().lights;
  const Eigen::Vector3d centre(p.x, p.y, model_->ir_height);
  for (std::size_t l = 0; l < lights.size(); ++l) {
    if (!world_->light_on(static_cast<int>(l))) continue;
    const Eigen::Vector3d& lp = lights[l].position;
    if ((lp - centre).norm() >= model_->light_table.back().first) continue;
    // One occlusion ray per light from the turret's centre: walls and closed doors cast shadows.
    if (!world_->clear_line(centre, lp, world::kGroupStatic | world::kGroupDoor)) continue;
    for (int i = 0; i < kSensorCount; ++i) {
      const auto& s = model_->sensors[i];
      const Eigen::Vector2d xy = Eigen::Vector2d(p.x, p.y) + rot * s.position;
      const Eigen::Vector3d at(xy.x(), xy.y(), model_->ir_height);
      const Eigen::Vector3d to_light = lp - at;
      const double d = to_light.norm();
      // Angular sensitivity in the horizontal plane: the receivers face sideways with a wide
      // vertical lobe, so a lamp hanging just above still reads as "ahead" of the sensor facing it.
      const Eigen::Vector2d heading(std::cos(p.theta + s.heading), std::sin(p.theta + s.heading));
      const Eigen::Vector2d flat = to_light.head<2>();
      const double c = flat.norm() > 1e-9 ? heading.dot(flat) / flat.norm() : 1.0;
      if (c <= 0) continue;
      out[i] += lights[l].intensity * lookup(model_->light_table, d) * std::pow(c, model_->light_exponent);
    }
  }
  for (double& v : out) v = std::clamp(std::round(v * (1.0 + model_->light_noise * noise.normal())), 0.0, 1023.0);
  return out;
}

Eigen::Vector2d Robot::grip_point_world() const {
  const Pose2 p = pose();
  return Eigen::Vector2d(p.x, p.y) + Eigen::Rotation2Dd(p.theta) * model_->grip_point;
}

int Robot::object_at_grip() const {
  const Eigen::Vector2d g = grip_point_world();
  int best = -1;
  double best_d = model_->capture_radius;
  for (std::size_t o = 0; o < world_->office().objects.size(); ++o) {
    if (world_->object_carried(static_cast<int>(o))) continue;
    const Eigen::Vector3d at = world_->object_pose(static_cast<int>(o)).translation();
    if (at.z() > 0.02) continue;  // not on the floor
    const double d = (at.head<2>() - g).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(o);
    }
  }
  return best;
}

void Robot::set_arm(bool down) {
  gripper_.arm_down = down;
  carry();
}

void Robot::set_grip(bool closed) {
  if (closed == gripper_.closed) return;
  gripper_.closed = closed;
  if (closed) {
    // Only a lowered gripper can take an object from the floor.
    if (gripper_.arm_down && gripper_.held < 0) {
      gripper_.held = object_at_grip();
      if (gripper_.held >= 0) world_->set_object_carried(gripper_.held, true);
    }
  } else if (gripper_.held >= 0) {
    // Released: it stands on the floor below the grip point.
    const int o = gripper_.held;
    gripper_.held = -1;
    const Pose2 p = pose();
    const Eigen::Vector2d g = grip_point_world();
    Eigen::Isometry3d at = Eigen::Translation3d(g.x(), g.y(), 0.0) * Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
    world_->set_object_carried(o, false);
    world_->set_object_pose(o, at);
  }
  carry();
}

void Robot::carry() {
  if (gripper_.held >= 0) {
    const Pose2 p = pose();
    const Eigen::Vector2d g = grip_point_world();
    const double z = gripper_.arm_down ? 0.0005 : model_->carry_height;
    world_->set_object_pose(gripper_.held,
                            Eigen::Translation3d(g.x(), g.y(), z) * Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()));
  }
  gripper_.object_present = gripper_.held >= 0 || (gripper_.arm_down && !gripper_.closed && object_at_grip() >= 0);
}

void Robot::after_step() {
  // Odometry from whole encoder ticks (0.08 mm each on the Khepera II).
  const long tl = static_cast<long>(std::floor(ticks_left_)), tr = static_cast<long>(std::floor(ticks_right_));
  const double dl = static_cast<double>(tl - seen_left_) / model_->ticks_per_metre;
  const double dr = static_cast<double>(tr - seen_right_) / model_->ticks_per_metre;
  seen_left_ = tl;
  seen_right_ = tr;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / model_->axle_track;
  const double mid = odometry_.theta + 0.5 * dth;
  odometry_.x += ds * std::cos(mid);
  odometry_.y += ds * std::sin(mid);
  odometry_.theta = wrap(odometry_.theta + dth);
  carry();
}

Eigen::Isometry3d Robot::camera_pose() const {
  const Pose2 p = pose();
  const Eigen::Isometry3d base = Eigen::Translation3d(p.x, p.y, 0.0) * Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
  return base * model_->camera_mount;
}

}  // namespace officebot::robot
