#pragma once
/// \file What changes in the office during an episode and is visible to a renderer.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/world/office.hpp"

namespace officebot::world {

/// A body added to the office at run time (World::add_obstacle: a box blocking the corridor, a
/// person walking between rooms), drawn by the renderer as a box or an upright cylinder.
struct SceneObstacle {
  enum class Shape : std::uint8_t { Box, Cylinder };
  Shape shape = Shape::Box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< its centre, office frame (metres)
  /// Box: half sizes along its local x, y, z. Cylinder (axis local z): radius, radius, half height.
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  Rgb colour;
};

/// A snapshot of the office's mutable parts, indexed like OfficeModel's doors, objects and lights.
struct SceneState {
  std::vector<bool> door_open;
  /// Per object: the rigid transform from the object's place in the mesh to where it is now
  /// (identity = where the mesh file put it).
  std::vector<Eigen::Isometry3d> object_motion;
  std::vector<bool> light_on;
  /// Bodies added at run time, in the order they were added (none in an office as loaded).
  std::vector<SceneObstacle> obstacles;
};

}  // namespace officebot::world
