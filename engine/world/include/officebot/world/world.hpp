#pragma once
/// \file The simulated office during an episode: Bullet bodies for walls, doors and objects.
///
/// Bullet works in decimetres behind this interface (platform-notes.md: a 70 mm robot and 20 mm
/// walls in metres sit below Bullet's tuned range and its default 0.04-unit margin). Everything
/// public is in metres; kBulletPerMetre is the one conversion, used only by engine/world and
/// engine/robot.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/world/office.hpp"
#include "officebot/world/scene.hpp"

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace officebot::world {

inline constexpr double kBulletPerMetre = 10.0;

/// Collision groups, so that sensor rays can ignore the robot and what it carries.
enum CollisionGroup : int {
  kGroupStatic = 1 << 0,
  kGroupDoor = 1 << 1,
  kGroupObject = 1 << 2,
  kGroupRobot = 1 << 3,
  kGroupCarried = 1 << 4,
  kGroupObstacle = 1 << 5,     ///< bodies added at run time (World::add_obstacle)
};
inline constexpr int kSensedGroups = kGroupStatic | kGroupDoor | kGroupObject | kGroupObstacle;

struct PhysicsConfig {
  double step = 0.032;          ///< control step, seconds (Webots' default basic time step)
  int substeps = 4;             ///< Bullet steps per control step (8 ms each by default)
  double gravity = 9.81;        ///< m/s², along -z
  double wall_margin = 0.001;   ///< collision margin of the static meshes, metres
};

/// A body added at run time: static (a box in the corridor) or kinematic (moved by
/// set_obstacle_pose, e.g. a person). It collides with the robot and objects, IR rays see it
/// (kGroupObstacle is in kSensedGroups), World::scene() hands it to the renderer.
struct ObstacleSpec {
  SceneObstacle::Shape shape = SceneObstacle::Shape::Box;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.02);  ///< as SceneObstacle's, metres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();          ///< its centre
  Rgb colour{0.8f, 0.8f, 0.8f};
  bool kinematic = false;       ///< moved each step by set_obstacle_pose (pushes what it meets)
};

struct RayHit {
  double distance = 0;          ///< metres from the ray's start
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  int group = 0;                ///< CollisionGroup of what was hit
};

/// The mutable world (MuJoCo's "data" to OfficeModel's "model"). Move-only; owns every Bullet object.
class World {
 public:
  World(const OfficeModel& office, PhysicsConfig config = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  [[nodiscard]] const OfficeModel& office() const { return *office_; }
  [[nodiscard]] const PhysicsConfig& config() const { return config_; }

  /// Advances one control step (config().substeps Bullet steps). Simulated time comes only from here.
  void step();
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long steps() const { return steps_; }

  /// Called before every Bullet sub-step with its length (seconds): where actuators apply.
  void set_pre_substep(std::function<void(double)> fn);

  [[nodiscard]] bool door_open(int door) const;
  /// Opens or closes a door at run time: a closed door's panel becomes a collider (and black).
  void set_door_open(int door, bool open);
  [[nodiscard]] bool light_on(int light) const;
  void set_light_on(int light, bool on);

  /// Where an object's base centre is now (metres) and its heading.
  [[nodiscard]] Eigen::Isometry3d object_pose(int object) const;
  /// Puts an object at a pose (its base centre), at rest.
  void set_object_pose(int object, const Eigen::Isometry3d& pose);
  /// Carried objects follow the robot kinematically and are invisible to sensor rays.
  void set_object_carried(int object, bool carried);
  [[nodiscard]] bool object_carried(int object) const;

  /// Adds a body (ObstacleSpec); returns its index. Obstacles stay until the world is destroyed.
  int add_obstacle(const ObstacleSpec& spec);
  [[nodiscard]] int obstacle_count() const;
  /// Where an obstacle's centre is now.
  [[nodiscard]] Eigen::Isometry3d obstacle_pose(int obstacle) const;
  /// Moves an obstacle (its centre) at once: rays see it there from now on; a kinematic one gets
  /// the velocity of the move for the next World::step's contacts.
  void set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose);

  /// Closest hit along the segment, among the given collision groups.
  [[nodiscard]] std::optional<RayHit> ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                          int groups = kSensedGroups) const;
  /// True when nothing in `groups` blocks the segment.
  [[nodiscard]] bool clear_line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int groups) const;

  /// What a renderer needs to draw the office as it is now.
  [[nodiscard]] SceneState scene() const;

  /// Bullet, for engine/robot (which adds its body) only.
  [[nodiscard]] btDiscreteDynamicsWorld& dynamics();

 private:
  struct Bullet;
  const OfficeModel* office_;
  PhysicsConfig config_;
  std::unique_ptr<Bullet> bullet_;
  std::vector<bool> light_on_;
  double time_ = 0;
  long steps_ = 0;
};

}  // namespace officebot::world
