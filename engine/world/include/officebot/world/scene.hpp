#pragma once
/// \file What changes in the office during an episode and is visible to a renderer.
#include <vector>

#include <Eigen/Geometry>

namespace officebot::world {

/// A snapshot of the office's mutable parts, indexed like OfficeModel's doors, objects and lights.
struct SceneState {
  std::vector<bool> door_open;
  /// Per object: the rigid transform from the object's place in the mesh to where it is now
  /// (identity = where the mesh file put it).
  std::vector<Eigen::Isometry3d> object_motion;
  std::vector<bool> light_on;
};

}  // namespace officebot::world
