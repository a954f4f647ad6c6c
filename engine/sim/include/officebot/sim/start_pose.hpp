#pragma once
/// \file Random free start poses (the paper's §3.3: "we initially located the robot randomly"):
/// a position drawn uniformly over an area's floor triangles (world::FloorArea: whatever the
/// floor's shape, never outside the building), kept only when nothing the robot could
/// touch (walls, door frames, closed door panels, objects) lies within its radius plus a margin,
/// and a uniform heading. Deterministic for a generator: the experiments pass their "start" stream.
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/core/rng.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/floor.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/world.hpp"

namespace officebot::sim {

/// Where a random start may lie.
struct StartArea {
  enum class Kind : std::uint8_t {
    Anywhere,   ///< the corridor's or any room's floor (uniform over their triangles)
    Corridor,   ///< the corridor's floor nodes
    Room,       ///< one room's floor nodes
  };
  Kind kind = Kind::Anywhere;
  int room = 0;                        ///< Room: the room's id (1..N)

  /// "anywhere", "corridor" or "room-k"; throws std::invalid_argument saying what was expected.
  [[nodiscard]] static StartArea parse(std::string_view text);
  /// The text parse() reads.
  [[nodiscard]] std::string label() const;
  friend bool operator==(const StartArea&, const StartArea&) = default;
};

struct FreePoseOptions {
  double radius = 0.035;               ///< the robot's radius (RobotModel::radius), metres
  double margin = 0.01;                ///< clearance kept beyond the radius, metres
  double height = 0.015;               ///< height of the clearance rays, metres: above the floor, below the
                                       ///< door lintels (0.075), through objects (0.02 tall) and walls (0.10)
  int rays = 32;                       ///< spokes around the circle (see pose_is_free)
  int max_draws = 10000;               ///< candidates drawn before giving up
};

/// The floor of an area (office frame, metres): the triangles of a room's floor nodes, of the
/// corridor's, or of all of them. Throws std::invalid_argument for a room the office does not have
/// or when the area's floor has no triangles.
[[nodiscard]] world::FloorArea area_floor(const world::OfficeModel& office, const StartArea& area);

/// True when no sensed collider (kSensedGroups: walls, door frames, closed panels, objects) lies
/// within radius + margin of `at`: `rays` horizontal spokes at `height`, each cast from the centre
/// out to the circle and back in (a centre inside a collider is caught too), and the chords
/// between neighbouring spoke ends (a corner between two spokes is caught to 0.2 mm at 32 rays).
[[nodiscard]] bool pose_is_free(const world::World& world, const Eigen::Vector2d& at, const FreePoseOptions& options = {});

/// A position uniform over the area's floor triangles that pose_is_free accepts (and, for the
/// corridor or a room, where OfficeModel::room_at names that area), and a heading
/// uniform in [-pi, pi). Draws only from `rng` (pass a stream derived by name, e.g.
/// Rng(seed).derive("start")), four numbers per candidate. Throws std::runtime_error when
/// options.max_draws candidates were all blocked, and std::invalid_argument as area_floor does.
[[nodiscard]] robot::Pose2 random_free_pose(const world::World& world, const world::OfficeModel& office, Rng& rng,
                                            const StartArea& area, const FreePoseOptions& options = {});

}  // namespace officebot::sim
