#pragma once
/// \file Ground truth beside a camera frame (docs/perception-datasets.md): a per-pixel label
/// image, the depth buffer in metres, and, for each door in view, its box, visible fraction,
/// distance and bearing. Made by OsmesaCamera::capture_labelled, an opt-in second pass that never
/// slows the plain capture.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/core/image.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// What a pixel shows. A label id is `class * kLabelStride + instance` (a 16-bit value).
enum class LabelClass : std::uint16_t {
  None = 0,       ///< nothing drawn (seen above the walls); instance 0
  Static = 1,     ///< walls and other static geometry that is not a floor; instance 0
  Floor = 2,      ///< a floor; instance = room id, 0 for the corridor
  DoorFrame = 3,  ///< a door's frame (posts and lintel); instance = door index (OfficeModel::doors)
  DoorPanel = 4,  ///< a closed door's panel; instance = door index
  Lamp = 5,       ///< a light's lamp body; instance = light index
  Object = 6,     ///< an object; instance = object index
};
inline constexpr std::uint16_t kLabelStride = 1000;

[[nodiscard]] constexpr std::uint16_t make_label(LabelClass c, int instance) {
  return static_cast<std::uint16_t>(static_cast<int>(c) * kLabelStride + instance);
}
[[nodiscard]] constexpr LabelClass label_class(std::uint16_t label) {
  return static_cast<LabelClass>(label / kLabelStride);
}
[[nodiscard]] constexpr int label_instance(std::uint16_t label) { return label % kLabelStride; }
/// True for a door's frame or panel (of any door, or of door `door` when it is >= 0).
[[nodiscard]] constexpr bool is_door_label(std::uint16_t label, int door = -1) {
  const LabelClass c = label_class(label);
  return (c == LabelClass::DoorFrame || c == LabelClass::DoorPanel) && (door < 0 || label_instance(label) == door);
}

/// The label of each of the office's parts (index = OfficeModel::parts). Throws
/// std::invalid_argument if an instance does not fit (a room id, or more than 999 doors,
/// lights or objects).
[[nodiscard]] std::vector<std::uint16_t> part_labels(const world::OfficeModel& office);

/// A pixel box: columns [x0, x1) and rows [y0, y1), (0, 0) = the top-left pixel.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] int width() const { return x1 - x0; }
  [[nodiscard]] int height() const { return y1 - y0; }
  [[nodiscard]] bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// One door with at least one visible pixel (frame, or panel while closed).
struct DoorInView {
  int door = 0;              ///< index into OfficeModel::doors
  int room = 0;              ///< the room it opens into (its colour's room)
  world::Rgb colour;         ///< the room's (door's) colour
  bool open = true;          ///< open: seen in its colour; closed: black
  PixelBox box;              ///< of its visible pixels
  int pixels = 0;            ///< visible pixels
  /// Pixels it would cover drawn alone (nothing in front) on an image plane 3x the camera's in
  /// each direction at the same focal length, and the part of those inside the image.
  int unoccluded_pixels = 0, in_image_pixels = 0;
  double visible_fraction = 0;  ///< pixels / unoccluded_pixels (occlusion and truncation)
  double truncation = 0;        ///< 1 - in_image_pixels / unoccluded_pixels (cut by the image edge)
  double occlusion = 0;         ///< 1 - pixels / in_image_pixels (hidden by something in front)
  /// From the geometry (not the pixels): the doorway's centre (on the floor plan, at half the
  /// frame's height) in the camera frame.
  double distance = 0;       ///< metres, horizontal, camera to doorway centre
  double range = 0;          ///< metres, straight line, camera to doorway centre
  double bearing = 0;        ///< radians from the optical axis, positive left: atan2(y, x) in the camera frame
  double viewing_angle = 0;  ///< radians between the line of sight and the door's normal, [0, pi/2]; 0 = head-on
  bool from_room = false;    ///< seen from the room's side (else from the corridor's)
};

/// The camera frame and its ground truth, all top row first, width x height.
struct LabelledFrame {
  Image colour;
  std::vector<std::uint16_t> labels;  ///< label ids (make_label)
  /// Metres along the optical axis (the camera's local x: z-depth, not the ray's length);
  /// 0 where nothing was drawn.
  std::vector<float> depth;
  std::vector<DoorInView> doors;      ///< in door order

  [[nodiscard]] int width() const { return colour.width; }
  [[nodiscard]] int height() const { return colour.height; }
  [[nodiscard]] std::uint16_t label(int x, int y) const { return labels[static_cast<std::size_t>(y) * colour.width + x]; }
  [[nodiscard]] float depth_at(int x, int y) const { return depth[static_cast<std::size_t>(y) * colour.width + x]; }
};

/// The doorway's centre used for distance and bearing: door centre on the plan, at half the
/// frame's height (its part's bounds).
[[nodiscard]] Eigen::Vector3d door_centre(const world::OfficeModel& office, int door);

/// Geometry of a door relative to a camera: fills distance, range, bearing, viewing_angle and
/// from_room of `out`.
void door_geometry(const world::OfficeModel& office, int door, const Eigen::Isometry3d& camera_to_world,
                   DoorInView& out);

/// A false-colour picture of a label image for looking at (floors pale in their room colour,
/// walls grey, doors in their colour, closed panels dark red, lamps white, objects magenta).
[[nodiscard]] Image label_preview(const std::vector<std::uint16_t>& labels, int width, int height,
                                  const world::OfficeModel& office);

}  // namespace officebot::render
