#pragma once
/// \file Offices generated from a few parameters (docs/office.md, "Generated offices"): a number of
/// rooms on both sides of a corridor shaped straight, L, T or U, laid out and coloured from a seed,
/// written as an office folder (office.yaml in `officebot-office/1` plus its mesh, exported
/// through assimp as OBJ + MTL) that load_office reads like any other office.
///
/// Khepera II scale, as the built-in office: metres, x east, y north, z up; corridor legs 0.30 m
/// between wall centre lines, rooms 0.45 m deep and 0.80 or 0.55 m wide along the corridor.
/// Deterministic: the same spec gives the same bytes (for one assimp version, whose name is in
/// the OBJ's header comment).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/world/office.hpp"

namespace officebot::world {

/// The corridor's shape, built from straight legs (docs/office.md gives each layout).
enum class CorridorShape : std::uint8_t {
  Straight,   ///< one leg, E-W or N-S (the seed chooses)
  L,          ///< two legs meeting at a corner
  T,          ///< a bar of two arms and a stem meeting at a junction
  U,          ///< a bottom leg with a leg rising at each end
};

/// What a generated office is made from. Validated by check_spec (throws std::invalid_argument).
struct OfficeSpec {
  int rooms = 4;                                     ///< 3..8 (and within room_range(corridor))
  CorridorShape corridor = CorridorShape::Straight;
  std::uint64_t seed = 1;                            ///< hues, room sizes, door and place positions, rotation
  friend bool operator==(const OfficeSpec&, const OfficeSpec&) = default;
};

/// "straight", "L", "T", "U" (the letters in either case); nullopt for anything else.
[[nodiscard]] std::optional<CorridorShape> parse_corridor_shape(std::string_view text);
/// The name parse_corridor_shape reads: "straight", "L", "T" or "U".
[[nodiscard]] std::string_view corridor_name(CorridorShape shape);

/// The room counts a shape holds (inclusive): straight 3..6 (three rooms a side at most, so the
/// corridor stays under 2.5 m), L and T 3..8, U 4..8 (a room on each side of both rising legs).
struct RoomRange {
  int min = 3, max = 8;
};
[[nodiscard]] RoomRange room_range(CorridorShape shape);

/// Throws std::invalid_argument saying what was expected when the spec cannot be generated.
void check_spec(const OfficeSpec& spec);

/// "<corridor>-<rooms>-<seed>", e.g. "L-5-3": the folder name of a cached office.
[[nodiscard]] std::string office_key(const OfficeSpec& spec);

/// Dimensions of a generated office (metres; defaults are the built-in office's).
struct OfficeDimensions {
  double corridor_width = 0.30;   ///< between wall centre lines
  double room_depth = 0.45;       ///< across the corridor
  double room_wide = 0.80;        ///< the two room widths along the corridor
  double room_narrow = 0.55;
  double wall_thickness = 0.02, wall_height = 0.10;
  double door_width = 0.14;       ///< clear opening
  double post = 0.03;             ///< door posts: width along the wall = depth across it
  double lintel_z = 0.075;        ///< bottom of the lintel
  double panel_thickness = 0.01;
  double lamp_z = 0.09, lamp_size = 0.02;
  double object_radius = 0.008, object_height = 0.02, object_mass = 0.005;   ///< m, m, kg
  double min_leg = 0.40;          ///< shortest corridor arm, even without rooms
  double start_inset = 0.10;      ///< named starts this far from a corridor's dead end
};

/// One room of a layout.
struct PlannedRoom {
  int id = 0;                       ///< 1..N
  Eigen::AlignedBox2d region;       ///< between wall centre lines
  double hue = 0;                   ///< door hue, degrees [0, 360)
  Rgb colour;                       ///< the door frame's colour (saturated, bright)
  Rgb floor_colour;                 ///< the same hue, saturation 0.35
  Eigen::Vector2d door_centre;      ///< on the region's boundary, in the wall that faces the corridor
  Eigen::Vector2d into_room;        ///< unit normal of that wall, from the corridor into the room
  Eigen::Vector2d place;            ///< the place, the object and (0.09 m above) the light
};

/// A generated office before it is written: pure geometry, in the office frame.
struct OfficeLayout {
  OfficeSpec spec;
  OfficeDimensions dims;
  std::vector<PlannedRoom> rooms;              ///< in id order
  std::vector<Eigen::AlignedBox2d> corridor;   ///< disjoint leg rectangles (one floor node each)
  std::vector<StartPose> starts;               ///< heading in radians, as OfficeModel has them
  Eigen::AlignedBox2d bounds;                  ///< of every room and corridor rectangle
};

/// Lays out the office of `spec` (throws std::invalid_argument as check_spec does).
[[nodiscard]] OfficeLayout plan_office(const OfficeSpec& spec, const OfficeDimensions& dims = {});

/// Writes office.obj and office.mtl (assimp's OBJ exporter), then office.yaml, into an existing
/// folder. Returns the path of office.yaml. Throws std::runtime_error when a file cannot be written.
std::filesystem::path write_office(const OfficeLayout& layout, const std::filesystem::path& folder);

/// Generates `spec` into `dir` (made if missing): the files are written into a hidden folder beside
/// it and renamed into place, office.yaml last, so `dir` never holds a half office that looks whole.
/// Returns the path of office.yaml.
std::filesystem::path generate_office(const OfficeSpec& spec, const std::filesystem::path& dir);

/// `root`/office_key(spec)/office.yaml, generated when missing. Safe between threads and processes
/// sharing `root`: each writes its own copy into a hidden folder and renames it into place; a loser
/// finds the winner's (byte-identical) folder and removes its own.
std::filesystem::path cached_office(const OfficeSpec& spec, const std::filesystem::path& root);

}  // namespace officebot::world
