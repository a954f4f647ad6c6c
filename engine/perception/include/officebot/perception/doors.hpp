#pragma once
/// \file Door detection by colour on camera frames (OpenCV). The colours to look for come from
/// the office file, never from code: each room's colour gives a hue band.
#include <vector>

#include "officebot/core/image.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/office.hpp"

namespace officebot::perception {

/// An open door seen in its room's colour.
struct DoorSighting {
  int room = 0;            ///< room id whose colour this is
  double bearing = 0;      ///< radians of the blob's centre from the optical axis, positive left
  double width = 0;        ///< apparent width: bounding box width / image width
  double height = 0;       ///< apparent height: bounding box height / image height
  int area = 0;            ///< pixels in the blob
  /// Lower edge of the bounding box as a fraction of the image height (1 = the image's bottom):
  /// where the frame's posts stand on the floor, for a ground-plane range.
  double bottom = 0;
  /// Left and right edges of the bounding box as fractions of the image width (0 = left
  /// edge): a blob touching an edge is cut off by the frame.
  double left = 0, right = 0;
  /// Lowest row of the blob within its leftmost and rightmost columns (fractions of the height):
  /// where the two posts stand on the floor, so one frame gives the door's wall line.
  double bottom_left = 0, bottom_right = 0;
};

/// A closed (black) door.
struct ClosedDoorSighting {
  double bearing = 0;
  double width = 0;
  double height = 0;
  int area = 0;
};

struct Findings {
  std::vector<DoorSighting> doors;        ///< at most one per room: its largest blob
  std::vector<ClosedDoorSighting> closed; ///< largest first
  /// The floor just ahead: a room id, 0 for the (grey) corridor, -1 when undecided.
  int floor_room = -1;
  [[nodiscard]] const DoorSighting* door(int room) const;
};

/// Thresholds, in HSV with every channel in [0, 1] and hue in degrees.
struct DetectorConfig {
  double door_saturation = 0.55;   ///< a door frame is at least this saturated
  double door_value = 0.20;        ///< ... and at least this bright
  double hue_tolerance = 20;       ///< degrees either side of the room colour's hue
  double black_value = 0.08;       ///< a closed door is darker than this
  double min_area = 0.002;         ///< smallest blob, as a fraction of the image
  double floor_strip = 0.15;       ///< bottom fraction of the image read as "the floor ahead"
  double floor_saturation_min = 0.12, floor_saturation_max = 0.55;  ///< pale room floors
  double grey_saturation = 0.08;   ///< the corridor floor is greyer than this
  double grey_value_max = 0.75;    ///< ... and darker than this (walls are brighter)
  double floor_majority = 0.5;     ///< share of the strip one class needs to decide
};

/// Finds doors by colour. Const after construction: one detector serves many frames and threads.
class DoorDetector {
 public:
  DoorDetector(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics, DetectorConfig config = {});
  [[nodiscard]] Findings detect(const Image& frame) const;
  [[nodiscard]] const DetectorConfig& config() const { return config_; }
  /// Hue of each room's colour, degrees, in room order.
  [[nodiscard]] const std::vector<double>& room_hues() const { return hues_; }

 private:
  std::vector<int> room_ids_;
  std::vector<double> hues_;
  double focal_px_per_width_ = 0;  ///< focal length / image width
  DetectorConfig config_;
};

/// Hue in degrees [0, 360), saturation and value in [0, 1] of a linear RGB colour.
void rgb_to_hsv(double r, double g, double b, double& h, double& s, double& v);

}  // namespace officebot::perception
