#pragma once
/// \file The office model: what was loaded from an office's YAML and its mesh (const after load).
///
/// Units are metres and radians; the frame is x east, y north, z up, whatever the mesh file's
/// own up axis was (the YAML says it, and the loader converts once).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace officebot::world {

/// A linear RGB colour, each channel in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// What a mesh node is for; decided by the YAML, not by its name.
enum class PartRole {
  Static,       ///< walls, floors, furniture: static collision geometry, always drawn
  DoorFrame,    ///< a door's frame: static geometry, drawn in the door colour (black when closed)
  DoorPanel,    ///< a door's panel: collides and is drawn only while the door is closed (black)
  Lamp,         ///< a light's visible body: drawn emissive, no collision
  Object,       ///< an object the gripper can hold: a dynamic body
};

/// One mesh node's triangles, in the office frame (the node's transforms already applied).
struct MeshPart {
  std::string node;                       ///< node name in the mesh file
  PartRole role = PartRole::Static;
  int owner = -1;                         ///< door index (DoorFrame/DoorPanel), light or object index
  Rgb colour;                             ///< material diffuse colour
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;   ///< one per position
  std::vector<std::uint32_t> indices;     ///< three per triangle
  Eigen::AlignedBox3f bounds;
};

struct Room {
  int id = 0;                   ///< positive; the number the paper uses (1..4 in the built-in office, any ids elsewhere)
  std::string name;
  Rgb colour;                   ///< the room's and its door's colour
  Eigen::AlignedBox2d region;   ///< floor region (axis-aligned), metres
  std::vector<std::string> floor_nodes;
};

struct Door {
  int room = 0;                 ///< id of the room it opens into
  int room_index = 0;           ///< index into OfficeModel::rooms
  std::string frame_node, panel_node;
  bool open = true;             ///< state at the start of an episode
  Eigen::Vector2d centre;       ///< centre of the doorway on the floor plane
  Eigen::Vector2d into_room;    ///< unit normal pointing from the corridor into the room
  double width = 0;             ///< clear opening, metres
};

struct Light {
  std::string id;
  int room = 0;
  Eigen::Vector3d position;
  double intensity = 1.0;       ///< relative; 1 = the robot file's calibrated lamp
  std::string lamp_node;        ///< optional visible body
};

/// Where objects are fetched or delivered (under a light).
struct Place {
  std::string id;
  int room = 0;
  Eigen::Vector2d position;
  double radius = 0.05;         ///< "at the place" within this distance
};

struct Object {
  std::string id;
  std::string node;
  int part = -1;                ///< index into OfficeModel::parts
  double mass = 0.005;          ///< kg
  double radius = 0, height = 0;///< collision cylinder fitted to the node's bounds
  Eigen::Vector3d position;     ///< centre of the base, from the mesh
};

struct StartPose {
  std::string name;
  Eigen::Vector3d pose;         ///< x, y, heading (radians, counter-clockwise from +x)
};

/// The lighting presets an office may name (`lighting:` in its YAML, docs/formats.md). What each
/// one means is the renderer's business (render/lighting.hpp); the loader only checks the name.
inline constexpr const char* kLightingPresets[] = {"default", "flat", "lambert", "headlight", "shadows", "specular", "dim"};

/// The office's choice of lighting: a preset by name and, optionally, the colour seen above the
/// walls (the preset's own when absent).
struct LightingChoice {
  std::string preset = "default";
  std::optional<Rgb> background;
};

struct OfficeModel {
  std::string name;
  std::filesystem::path source;            ///< the YAML file
  std::filesystem::path mesh_file;
  std::vector<MeshPart> parts;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<Light> lights;
  std::vector<Place> places;
  std::vector<Object> objects;
  std::vector<StartPose> starts;
  Eigen::AlignedBox3f bounds;              ///< of every part
  Rgb corridor_colour{0.55f, 0.55f, 0.55f};
  std::vector<std::string> corridor_floor_nodes;
  LightingChoice lighting;                 ///< optional `lighting:` key; default preset when absent

  /// True for a node named as a floor (a room's or the corridor's).
  [[nodiscard]] bool is_floor(const std::string& node) const;

  /// Index of the room with this id, or -1.
  [[nodiscard]] int room_index(int id) const;
  /// Room id whose region holds the point, or 0 for the corridor / outside every room.
  [[nodiscard]] int room_at(const Eigen::Vector2d& p) const;
  [[nodiscard]] const StartPose* start(const std::string& name) const;
  [[nodiscard]] int part_index(const std::string& node) const;
};

/// Loads an office from its YAML (which names its mesh). Any problem throws LoadError with the
/// file, line and what was expected; nothing is returned half-loaded.
OfficeModel load_office(const std::filesystem::path& yaml_file);
/// The same from text held in memory: `name` stands for the file in messages, the mesh is found
/// against `folder` (the folder the file would be in).
OfficeModel parse_office(const std::string& text, const std::string& name, const std::filesystem::path& folder);

/// The mesh's nodes as loaded by assimp (office frame, metres): the loader's first half, public
/// so that tests can compare the two formats of one office.
std::vector<MeshPart> load_mesh_parts(const std::filesystem::path& mesh_file, char up_axis, double unit);

}  // namespace officebot::world
