#pragma once
/// \file Faults in the world (docs/reliability.md, "Faults in the world"): doors that close and
/// open at random times, a box blocking the corridor, people walking between the rooms, a
/// departure room without its object, a light that fails. Every random draw comes from the
/// episode's seed through streams named "faults-doors" and "faults-people", so the same seed gives
/// the same faults whatever the thread count. A World without faults is never touched by them:
/// with DeliveryConfig::faults unset an episode is exactly what it was (the golden hashes).
///
/// The sensor and drive faults (IR, light and camera noise, wheel slip) are the robot model's and
/// the camera port's settings: the caller applies them (apply_to(RobotModel&); the camera noise
/// is the app's, which owns the renderer); Faults only records them in the trace.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/robot/robot.hpp"
#include "officebot/world/floor.hpp"
#include "officebot/world/world.hpp"

namespace officebot::sim {

/// Each door (of the listed rooms) stays open, then closed, for durations drawn from exponential
/// distributions with these means, from its start state on, for the whole episode.
struct DoorFaults {
  double mean_open_steps = 2000;       ///< mean of an open spell, steps
  double mean_closed_steps = 1000;     ///< mean of a closed spell, steps
  std::vector<int> rooms;              ///< room ids whose doors toggle; empty: every door
};

/// A static box standing on the floor (a blocked corridor).
struct BoxObstacle {
  Eigen::Vector2d centre{0, 0};        ///< metres, office frame
  Eigen::Vector2d size{0.04, 0.28};    ///< along x and y, metres
  double height = 0.06;                ///< metres (the walls are 0.10 high)
};

/// People: kinematic upright cylinders walking between the rooms through the doorways.
struct PeopleFaults {
  int count = 1;
  double speed = 0.05;                 ///< m/s (the robot cruises at 0.04-0.05)
  double radius = 0.02;                ///< m
  double height = 0.12;                ///< m
  long max_pause_steps = 300;          ///< at each destination a person stands still a uniform 0..this many steps
  /// A person kept waiting this many steps in a row by the robot in its way gives way: it steps
  /// back along the way it came (give_way_distance, never beyond where its walk began) and stands
  /// there as long again before going on. 0: it waits for as long as the robot stays.
  long give_way_steps = 60;
  double give_way_distance = 0.20;     ///< m
};

/// A light goes out at a step (and stays out).
struct LightFailure {
  int room = 0;                        ///< the room whose light fails
  long at_step = 1;
};

struct FaultConfig {
  std::optional<DoorFaults> doors;
  std::optional<BoxObstacle> block;
  std::optional<PeopleFaults> people;
  int object_removed_room = 0;         ///< the object standing in this room is taken out before the episode (0: none)
  std::optional<LightFailure> light;
  std::optional<double> ir_noise;      ///< RobotModel::ir_noise (relative sd of a reading)
  std::optional<double> light_noise;   ///< RobotModel::light_noise
  std::optional<double> wheel_slip;    ///< RobotModel::slip (fraction of wheel travel lost)
  std::string camera_noise;            ///< the camera effects the app's camera port adds ("" none), for the record

  /// Sets the model's noise and slip to the overrides given.
  void apply_to(robot::RobotModel& model) const;
};

/// A door's scheduled change.
struct DoorToggle {
  long step = 0;                       ///< 1-based step at whose start it happens
  int door = 0;                        ///< index into OfficeModel::doors
  bool open = false;                   ///< the state it changes to
  friend bool operator==(const DoorToggle&, const DoorToggle&) = default;
};

/// Every door change of `faults` up to `horizon` steps, by step (then door): a function of the
/// office's doors, `seed` and the means only. Door d's spells come from
/// Rng(seed).derive("faults-doors").derive(d); a spell lasts round(-mean·ln(1-u)) steps, at least 1.
[[nodiscard]] std::vector<DoorToggle> door_schedule(const DoorFaults& faults, const world::OfficeModel& office,
                                                    std::uint64_t seed, long horizon);

/// The box across the corridor, read from the corridor's floor triangles (any corridor shape):
/// centred at `at` (nullopt: the middle of the corridor's cross-section through the corridor floor's
/// point nearest to its bounding box's centre), 0.04 m along the corridor and as wide as the floor's
/// run across it there (the narrower of the x and y runs through the corridor point nearest `at`).
/// Throws std::invalid_argument when the office has no corridor floor.
[[nodiscard]] BoxObstacle corridor_block(const world::OfficeModel& office,
                                         const std::optional<Eigen::Vector2d>& at = std::nullopt);

/// The box as the world's body: a static box standing on the office's floor, in the faults' box colour.
[[nodiscard]] world::ObstacleSpec box_spec(const BoxObstacle& box, const world::OfficeModel& office);

/// The faults of one episode, applied to its world. Construct it after the World and before the
/// robot is placed (the box and the removal are in place for the start pose's checks); then
/// call before_step at the start of every step.
class Faults {
 public:
  Faults(FaultConfig config, world::World& world, std::uint64_t seed, long horizon);

  /// Step `step`'s faults, before the sense phase: at step 1 one record per fault in force (the
  /// set-up) and the people placed clear of the robot; then the doors due (a closing waits while
  /// the robot stands in the doorway), the light failure, the people's moves (a person waits
  /// while the robot stands in its way). Records ("fault: door 2 closes") go to `records`.
  void before_step(long step, const robot::Robot& robot, std::vector<std::string>& records);

  [[nodiscard]] const FaultConfig& config() const { return config_; }
  [[nodiscard]] const std::vector<DoorToggle>& schedule() const { return schedule_; }
  [[nodiscard]] int people() const { return static_cast<int>(people_.size()); }
  /// Person i's position on the floor now (metres) and the distance it has walked.
  [[nodiscard]] Eigen::Vector2d person_position(int i) const { return people_.at(i).at; }
  [[nodiscard]] double person_walked(int i) const { return people_.at(i).walked; }
  /// The world's obstacle index of person i, and of the box (-1 without one).
  [[nodiscard]] int person_obstacle(int i) const { return people_.at(i).obstacle; }
  [[nodiscard]] int block_obstacle() const { return block_; }
  /// The removed object (index into OfficeModel::objects), or -1.
  [[nodiscard]] int removed_object() const { return removed_; }

 private:
  struct Person {
    int obstacle = -1;
    Eigen::Vector2d at{0, 0};
    int room = 0;                      ///< room it stands in or heads for last (0 corridor)
    std::vector<Eigen::Vector2d> path; ///< waypoints still ahead
    long pause = 0;                    ///< steps still to stand
    double walked = 0;
    std::vector<Eigen::Vector2d> behind;  ///< the last waypoints reached (or where it started), latest last
    long waited = 0;                   ///< steps in a row kept waiting by the robot
    bool giving_way = false;           ///< stepping back along the way it came, to stand there
    long give_way_left = 0;            ///< waypoints still to reach back to the farthest point
  };
  void place_people(const robot::Robot& robot);
  void plan_trip(Person& p);
  void walk(Person& p, const robot::Robot& robot);
  [[nodiscard]] Eigen::Vector2d room_point(int room);
  [[nodiscard]] bool robot_in_doorway(int door, const robot::Robot& robot) const;

  FaultConfig config_;
  world::World* world_;
  std::vector<DoorToggle> schedule_;
  std::size_t next_toggle_ = 0;
  std::vector<DoorToggle> waiting_;    ///< closings held back while the robot is in the doorway
  Rng people_rng_;
  world::FloorArea corridor_;          ///< the people's way between doors
  std::vector<Person> people_;
  int block_ = -1;
  int removed_ = -1;
};

}  // namespace officebot::sim
