#pragma once
/// \file From sensors to propositions: the stateful Perceiver that, every step, turns the camera's
/// findings, the IR and light readings and the gripper's sensors into the truth values the
/// behaviour networks read (assets/networks/propositions.yaml), relative to the current target
/// (the room and mode the active task module was bound with).
///
/// The robot has no map: nothing here reads the true pose or the office's geometry. Where the
/// robot is comes from the floor colour the camera saw ahead, matched to the odometry position
/// that floor point later lies under; the door just passed, the last bearing of the wanted door
/// and the delivery made are remembered. Every threshold is data (assets/networks/perception.yaml,
/// documented in docs/episode.md).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "officebot/behaviour/vocabulary.hpp"
#include "officebot/perception/door_tracker.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/robot/robot.hpp"

namespace officebot::perception {

/// Proposition thresholds. IR values are 10-bit readings (the calibration table maps them to
/// distances: 450 ≈ 20 mm, 150 ≈ 50 mm, 85 ≈ 95 mm from the sensor); light values are the light
/// sensors' readings (ambient 5; about 290 beside a lamp hung 90 mm up).
struct PropositionThresholds {
  // Camera: the wanted door. Its position is estimated from the blob's bearing and the floor
  // point under its lower edge (ground-plane range) and kept in the odometry frame.
  double door_reach = 0.45;          ///< m: door-seen once the frame's edges are triangulated and the door is this close
  double door_facing_width = 0.5;    ///< blob width (image fraction) of a door faced head-on: door-seen at once
  double door_centred = 0.10;        ///< |bearing| (rad) for door-centred
  double door_near_width = 0.75;     ///< blob width / image width for door-near ...
  double door_near_range = 0.10;     ///< ... or the estimate this close (m)
  double door_edge_margin = 0.02;    ///< a blob this close to the image's side is cut off: no bearing ray from it
  double door_spread = 0.10;         ///< rad of ray directions needed to triangulate (else ground-plane range)
  double door_min_aspect = 0.45;     ///< blob width / height (in pixels) of a whole frame (a lone post is ≈ 0.3)
  double door_ray_fade = 0.98;       ///< each new ray scales the older ones by this (recent rays count more)
  double door_ground_range = 0.35;   ///< m: closer than this the floor under the posts gives the door (not the rays)
  double door_ray_gate = 0.05;       ///< m: once an edge is well triangulated (2.5 × door_spread), a ray passing farther than this from it is ignored
  double door_align = 0.6;           ///< rad: the passage latches only with the heading this close to the door's normal
  double door_lateral = 0.04;        ///< m off the door's normal line: the stand-off point is approached again
  double door_pass_distance = 0.30;  ///< m of odometry the passage through a near door stays latched
  double door_memory = 0.6;          ///< m travelled after which an unseen door estimate is forgotten
  double door_bearing_gate = 0.3;    ///< rad: a door seen whole this far off its estimate's bearing (door_miss_frames frames) is estimated anew
  int door_bumps = 2;                ///< failed passages (an obstacle ahead, or no doorway crossed) after which the door's estimate is dropped
  /// A post felt on one side (IR obstacle left or right) during a passage: the doorway's centre
  /// lies further the other way; the estimate moves this far (m) along the wall, once per passage.
  double door_nudge = 0.02;
  int door_miss_frames = 6;          ///< fresh frames in a row that miss a door estimated within reach and in view: it is dropped
  double door_closed_width = 0.30;   ///< a black blob this wide (image fraction) is a closed door
  double door_closed_bearing = 0.35; ///< ... within this |bearing| (rad)
  double door_closed_search = 1.2;   ///< m searched in the corridor without the wanted colour before a black door counts as it
  double door_standoff = 0.12;       ///< m in front of a door on its wall's normal: where the approach heads first
  double waypoint_radius = 0.03;     ///< m: a remembered point counts as reached within this
  double doorway_range = 0.8;        ///< m: a doorway of any colour seen whole from the corridor this close is remembered where the floor under its posts is
  double doorway_alongside = 0.15;   ///< m: a doorway seen from the corridor is beside the robot while its centre is this close ahead or behind ...
  double doorway_ahead = 0.15;       ///< m: a doorway's centre this close ahead, within doorway_across of the heading line, is ahead
  double doorway_across = 0.08;      ///< m
  double doorway_lateral = 0.30;     ///< ... and this close to the side (follow_wall crosses its gap as if it were wall)
  // Where the robot is.
  double floor_match_radius = 0.02;  ///< m: a floor sample lies under the robot within this distance
  int floor_memory = 400;            ///< floor samples kept
  double floor_sample_spacing = 0.004;  ///< m between stored samples
  double clear_distance = 0.10;      ///< m travelled inside the wanted room for at-goal-room (and into the corridor before a door is taken on)
  // Light sensors.
  double light_seen = 20;            ///< max reading minus ambient for light-seen
  double under_light = 272;          ///< max reading for under-light
  double object_zone = 230;          ///< max reading near the lamp where front IR hits count as the object
  // A dark lamp, seen by the camera (while the light sensors see no light): where it hangs.
  double lamp_range = 0.9;           ///< m: a lamp seen farther than this is not taken (another room's, through a door)
  double lamp_ahead = 0.15;          ///< rad: light-ahead when the lamp's bearing is within this
  double lamp_under = 0.015;         ///< m: under-light when the grip point is this close below the lamp's centre
  double lamp_zone = 0.10;           ///< m: the object zone (front IR is the object) within this of it
  // IR.
  double obstacle = 450;             ///< reading for obstacle-* (≈ 20 mm from the sensor) ...
  double obstacle_release = 350;     ///< ... which stays true until the reading falls below this (≈ 25 mm)
  /// The sensors across the heading (±90°: 0 and 5) count for obstacle-left/right only at this
  /// reading (≈ 10 mm), scaled onto obstacle and obstacle_release: a doorway's post or a person
  /// passing beside a robot that drives on is no danger, and turning from it in a doorway 14 cm
  /// wide (backing off as it turns) rocked the robot from post to post (issue 15).
  double obstacle_beside = 1000;
  /// corridor-ahead: in a room that is not the wanted one, the corridor's grey fills at least this
  /// share of the floor strip ...
  double corridor_ahead_share = 0.5;
  /// ... and the front sensors (2, 3) read less than this (≈ 80 mm: no wall in the strip's way).
  double corridor_ahead_clear = 100;
  /// person-ahead: an obstacle sensed by the IR (obstacle-front/left/right) while the last frame
  /// shows a person at least this wide (image fraction; ≈ 8 cm from the camera): the obstacle is
  /// a person, who steps aside when waited for, not a wall to turn from.
  double person_ahead_width = 0.4;
  /// ... for at most this many updates in a row: a person who stands on (paused where it was
  /// going, or waiting itself) is an obstacle to turn from, until it is out of the way.
  int person_wait_steps = 100;
  double wall = 85;                  ///< reading for wall-left/right (≈ 95 mm from the side sensor)
  double object_near = 400;          ///< front reading (sensors 2, 3) for object-near (object within grip reach)
  double object_seen = 100;          ///< front-arc reading (sensors 1-4) to steer to the object by IR
  int stuck_steps = 250;             ///< while a task module is active: odometry moved less than stuck_distance over this many steps ...
  double stuck_distance = 0.05;      ///< ... (m) and turned less than stuck_turn from any of them:
  double stuck_turn = 1.5;           ///< ... (rad) stuck (pinned against a wall, rocking between two behaviours)
  double escape_distance = 0.06;     ///< m of odometry the escape (stuck) lasts, towards the most open side
};

struct PerceptionConfig {
  DetectorConfig detector;
  PropositionThresholds thresholds;
  std::string source;                ///< the file it was read from ("" = defaults)
};

/// Reads a perception file (`format: officebot-perception/1`); bad input throws LoadError with
/// file:line:column. Keys not given keep the defaults above.
[[nodiscard]] PerceptionConfig load_perception_config(const std::filesystem::path& file);
[[nodiscard]] PerceptionConfig parse_perception_config(const std::string& text, const std::string& name);

/// What the active task module was bound with; the propositions are relative to it.
struct Target {
  enum class Kind : std::uint8_t { None, GoToRoom, FindObjects };
  Kind kind = Kind::None;
  int room = 0;                      ///< go-to-room: the room to reach; find-objects: the room searched
  bool deliver = false;              ///< find-objects: deliver (true) or fetch (false)
  friend bool operator==(const Target&, const Target&) = default;
};

/// One step's sensor data, as the robot has it (no true pose).
struct SensorInput {
  const Findings* findings = nullptr;  ///< the last camera frame's findings (null: no frame)
  /// The findings come from a frame taken this step. False: from an earlier frame (the camera
  /// looks every k steps), taken at frame_odometry; its bearings are then turned by the odometry
  /// since, and what it says of where things are was already taken in.
  bool fresh_frame = true;
  robot::Pose2 frame_odometry;         ///< the odometry when that earlier frame was taken
  robot::SensorReadings ir{};
  robot::SensorReadings light{};
  bool arm_down = false;               ///< the arm's state (commanded, known to the robot)
  bool grip_closed = false;
  bool object_present = false;         ///< the presence sensor between the fingers
  robot::Pose2 odometry;               ///< dead reckoning from the wheel encoders
};

/// Numbers the motor primitives steer by (radians, positive left), beside the propositions.
struct Percept {
  std::optional<double> door;          ///< the wanted door's bearing (or the remembered one while passing it)
  std::optional<double> exit;          ///< the bearing of the door of the room the robot is in (to leave it)
  std::optional<double> corridor;      ///< while corridor-ahead holds: the bearing of the corridor's grey in the floor strip
  std::optional<double> object;        ///< the object ahead (front IR, else the light's bearing)
  std::optional<double> light;         ///< the light: bearing of the readings' vector sum (or of a dark lamp seen)
  /// The light's bearing is a dark lamp's, seen by the camera: the light readings give no side
  /// (follow_light steers by the bearing).
  bool light_by_camera = false;
  std::optional<double> open;          ///< the most open side: opposite the IR readings' vector sum (stuck only)
  /// The side an obstacle ahead is turned to: +1 left; -1 right when it came into range at a
  /// corner of the corridor (a wall on the left, none on the right). Kept while it stays.
  int open_side = 1;
  int door_side = 1, exit_side = 1, object_side = 1, light_side = 1;  ///< where each was last seen: +1 left, -1 right
  /// A doorway seen from the corridor (of any colour) is beside the robot on the left / right: the
  /// wall's gap there is a door, not a corner (follow_wall crosses it straight on).
  std::array<bool, 2> doorway_beside{false, false};
  /// A doorway seen from the corridor lies straight ahead, close (a corridor's end with a door in
  /// it): follow_wall turns from it as from the end wall, instead of driving into the room.
  bool doorway_ahead = false;
  /// The side a search keeps its wall on (follow_wall side `search`): +1 left, -1 right. Right,
  /// unless the wanted room's doorway is in the learned map when the robot first stands in the
  /// corridor for this target: then the side it lies on, kept until the target changes.
  int search_side = -1;
  /// m travelled since a wall was last in following range on the left / right (side or diagonal
  /// IR at least `wall`); 0 at the start.
  std::array<double, 2> wall_since{0, 0};
  int room = -1;                       ///< where the robot believes it is: room id, 0 corridor, -1 unknown
  double light_max = 0;                ///< the largest light reading
  bool passing = false;                ///< a near door's passage is latched
  std::optional<Eigen::Vector2d> door_at;  ///< the wanted door's estimated position (odometry frame)
  std::optional<Eigen::Vector2d> exit_at;  ///< the exit door's estimated position (odometry frame)
  std::optional<Eigen::Vector2d> door_waypoint;  ///< the stand-off point in front of the wanted door
  std::optional<Eigen::Vector2d> exit_waypoint;  ///< the stand-off point in front of the exit door
};

/// What the Perceiver finds each step: one truth value per built-in observed proposition (the
/// rules register_builtin_propositions registers read them, registry.hpp; a downstream rule may
/// too). kFactNames gives the proposition each one is registered as.
enum class Fact : std::uint8_t {
  DoorSeen, DoorCentred, DoorNear, DoorClosed, DoorPassed, InCorridor, InRoom, AtGoalRoom, LightSeen,
  LightAhead, UnderLight, ObjectNear, ObjectHeld, ArmDown, ObjectHandled, ObstacleFront, ObstacleLeft,
  ObstacleRight, WallLeft, WallRight, Stuck, CorridorAhead, PersonAhead, Count
};
/// The registered name of each Fact, in Fact order.
inline constexpr std::array<const char*, static_cast<std::size_t>(Fact::Count)> kFactNames{
    "door-seen",  "door-centred", "door-near",      "door-closed",    "door-passed",   "in-corridor",   "in-room",
    "at-goal-room", "light-seen", "light-ahead",    "under-light",    "object-near",   "object-held",   "arm-down",
    "object-handled", "obstacle-front", "obstacle-left", "obstacle-right", "wall-left", "wall-right",
    "stuck", "corridor-ahead", "person-ahead",
};

struct Facts {
  std::array<bool, static_cast<std::size_t>(Fact::Count)> values{};
  [[nodiscard]] bool operator[](Fact f) const { return values[static_cast<std::size_t>(f)]; }
};

class PropositionRegistry;
struct PropositionCall;

/// The stateful perception of one robot. Construct once per episode; call set_target at every
/// module change, update every step.
class Perceiver {
 public:
  /// The observed propositions of the vocabulary are looked up in the engine's registry
  /// (PropositionRegistry::builtin()). Throws std::invalid_argument when one is not registered.
  Perceiver(const behaviour::Vocabulary& vocabulary, const robot::RobotModel& robot, PerceptionConfig config = {});
  /// The same with `registry` (a downstream project's, with its own propositions added); the
  /// rules are copied, the registry need not outlive the Perceiver.
  Perceiver(const behaviour::Vocabulary& vocabulary, const robot::RobotModel& robot, PerceptionConfig config,
            const PropositionRegistry& registry);

  /// The active task module's binding changed: per-target memory is reset, the place belief stays.
  void set_target(const Target& target);
  [[nodiscard]] const Target& target() const { return target_; }

  /// Sets every observed proposition of the vocabulary from this step's sensors (derived ones
  /// are left to ModuleSet::step). Allocates nothing after the first steps.
  const behaviour::PropositionTable& update(const SensorInput& in);

  [[nodiscard]] const behaviour::PropositionTable& propositions() const { return table_; }
  [[nodiscard]] const Percept& percept() const { return percept_; }
  [[nodiscard]] const PerceptionConfig& config() const { return config_; }
  /// This step's findings (the built-in propositions' values, whether the vocabulary has them or not).
  [[nodiscard]] const Facts& facts() const { return facts_; }

 private:
  using Id = Fact;
  void set(Id id, bool value);
  void update_place(const SensorInput& in);
  /// in-corridor, in-room, at-goal-room; true when in the target room.
  bool update_room();
  struct Lights {
    bool under = false;                ///< under-light
    bool near_lamp = false;            ///< within the object zone of the lamp
  };
  Lights update_light(const SensorInput& in);
  /// zone: near the lamp while finding objects (the front arc's echoes are the object).
  void update_ir(const SensorInput& in, bool zone);
  void update_gripper(const SensorInput& in, bool in_room, bool under, bool zone);
  void update_doors(const SensorInput& in);
  /// corridor-ahead and Percept::corridor.
  void update_corridor_ahead(const SensorInput& in);
  /// This update's state and the camera's geometry, as the door trackers read them.
  [[nodiscard]] TrackView view() const;
  /// A lamp in view while finding objects: its centre in the odometry frame (lamp_).
  void update_lamp(const SensorInput& in);

  struct FloorSample {
    Eigen::Vector2d at;                ///< odometry-frame point the floor was seen at
    int room = 0;
  };
  PerceptionConfig config_;
  robot::RobotModel robot_;
  double focal_ = 1;                   ///< pixels
  double ambient_ = 5;
  Eigen::Vector2d look_ahead_{0.11, 0.0};
  /// One per observed proposition of the vocabulary: its id, its registered rule, its parameters.
  struct Observed {
    behaviour::PropositionId id = 0;
    std::function<bool(const PropositionCall&)> rule;
    std::vector<double> parameters;
  };
  std::vector<Observed> observed_;
  Facts facts_;
  behaviour::PropositionTable table_;
  Percept percept_;
  Target target_;
  robot::Pose2 odo_;
  bool fresh_ = true;                  ///< this step's findings come from a frame taken now
  robot::Pose2 frame_odo_;             ///< the odometry when the findings' frame was taken

  // Memory across steps (kept over target changes).
  std::vector<FloorSample> floor_;     ///< ring buffer
  /// Per room id: the centre of its doorway as last seen whole from the corridor (odometry frame),
  /// the floor under both posts in view. The robot's learned map of doorways.
  std::vector<std::optional<Eigen::Vector2d>> doorways_;
  std::optional<int> search_side_;    ///< chosen for this target (none: not yet in the corridor)
  int left_room_ = -1;                 ///< the room the robot last came out of into the corridor
  std::array<double, 2> wall_seen_at_{0, 0};  ///< travelled when a wall was last in following range, left / right
  void update_doorways(const SensorInput& in);
  std::size_t floor_next_ = 0;
  std::optional<Eigen::Vector2d> last_sample_;
  int place_ = -1;                     ///< believed room (0 corridor, -1 unknown)
  double place_since_ = 0;             ///< travelled when the belief last changed
  double travelled_ = 0;               ///< odometry path length, m
  std::optional<Eigen::Vector2d> last_odo_;

  /// The doorway a room was entered by (odometry frame): the door's estimated centre and the unit
  /// normal of its wall into the room, when the robot came in by the door it was tracking (none
  /// otherwise: the way out is then found by its colour).
  struct Entry {
    Eigen::Vector2d at{0, 0};
    Eigen::Vector2d into{1, 0};
  };
  /// Per room id.
  std::vector<std::optional<Entry>> entered_by_;

  // Per target.
  DoorTracker door_, exit_;
  std::optional<Eigen::Vector2d> lamp_;  ///< a lamp's centre as last seen (odometry frame), while finding objects
  int exit_room_ = -1;
  double search_start_ = 0;            ///< travelled when the target was set
  /// Odometry positions of the last stuck_steps updates (a ring), and the escape in progress.
  std::vector<Eigen::Vector3d> recent_;  ///< x, y, unwrapped heading
  double turned_ = 0;                  ///< odometry heading, unwrapped
  std::optional<double> last_heading_;
  std::size_t recent_next_ = 0;
  struct Escape {
    double heading = 0;                ///< odometry heading to escape along
    double until = 0;                  ///< travelled at which it ends
    int updates_left = 0;              ///< or after this many more updates
  };
  std::optional<Escape> escape_;
  void update_stuck(const SensorInput& in);
  std::optional<double> entered_at_;   ///< travelled when the belief became the target room
  bool in_room_at_start_ = false;
  bool first_update_ = true;
  bool door_passed_ = false;
  bool released_here_ = false;         ///< deliver: released while under the light
  bool was_held_ = false;
  std::array<bool, 3> obstacle_{};    ///< front, left, right (with hysteresis)
  bool person_ahead_ = false;         ///< person-ahead as last set
  int person_steps_ = 0;              ///< updates in a row with a person close ahead (person-ahead's condition)
};

}  // namespace officebot::perception
