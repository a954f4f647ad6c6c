#pragma once
/// \file Door detection by colour on camera frames (OpenCV). The colours to look for come from
/// the office file, never from code: each room's colour gives a hue band.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "officebot/core/image.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/robot/robot.hpp"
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

/// A closed (black) door: a dark region filling a doorway-shaped box that stands on the floor line
/// (DoorDetector's closed-door test).
struct ClosedDoorSighting {
  double bearing = 0;          ///< radians of the region's centre above the horizon from the optical axis, positive left
  double width = 0;            ///< apparent width: bounding box width / image width
  double height = 0;           ///< apparent height: bounding box height / image height
  int area = 0;                ///< pixels in the region
  double left = 0, right = 0;  ///< edges of the bounding box, fractions of the width (0 = left edge)
  double top = 0, bottom = 0;  ///< edges of the bounding box, fractions of the height (0 = top edge)
  /// Horizontal distance to the door read from the region's edges and the door's size (m); 0 when
  /// the detector has no scene geometry (DoorGeometry) or both edges are cut by the image.
  double distance = 0;
};

/// A lamp's body seen in the lamps' colour, in the top lamp_strip of the image (above the
/// horizon, where no floor is): the largest such blob.
struct LampSighting {
  double bearing = 0;      ///< radians of the blob's centre from the optical axis, positive left
  /// Lowest and highest rows of the blob as fractions of the image height (1 = the bottom).
  double bottom = 0, top = 0;
  double left = 0, right = 0;  ///< edges of the bounding box, fractions of the width
  int area = 0;
  /// The lamp bodies' underside above the floor (metres, the lowest of the office's lamps):
  /// with the blob's lower edge it gives the lamp's range.
  double underside = 0;
  double half_depth = 0;   ///< half the lamp body's horizontal size, m: its centre lies this far beyond the lower edge seen
  /// The blob's brightness (the largest channel mean over its pixels, [0, 1]) is at least
  /// lamp_lit: the lamp is alight (a lit body is emissive, a dark one shaded like a wall).
  bool lit = false;
};

/// A person standing in view: the largest blob of the people's colour (DetectorConfig's person
/// band), when it is at least person_min_area of the image: a person near enough to matter.
struct PersonSighting {
  double bearing = 0;          ///< radians of the blob's centre from the optical axis, positive left
  double left = 0, right = 0;  ///< edges of the bounding box, fractions of the width (0 = left edge)
  double bottom = 0;           ///< lower edge of the bounding box, fraction of the height (1 = the bottom)
  int area = 0;                ///< pixels in the blob
};

struct Findings {
  std::vector<DoorSighting> doors;        ///< at most one per room: its largest blob
  std::vector<ClosedDoorSighting> closed; ///< every closed door found, largest first
  std::optional<LampSighting> lamp;       ///< a lamp body (lit or dark), when the office's lamps have a colour
  std::optional<PersonSighting> person;   ///< the largest person in view, when near enough (person_min_area)
  /// The floor just ahead: a room id, 0 for the (grey) corridor, -1 when undecided.
  int floor_room = -1;
  /// The corridor's grey in that strip: the share of its pixels, and the bearing (radians, positive
  /// left) of their mean column (0 when there are none).
  double corridor_share = 0, corridor_bearing = 0;
  [[nodiscard]] const DoorSighting* door(int room) const;
};

/// Thresholds, in HSV with every channel in [0, 1] and hue in degrees.
///
/// Brightness thresholds of doors are relative to the frame: its reference brightness is the
/// brightness_percentile quantile of the pixels' value (max of R, G, B), so a dimmer light or a
/// headlight moves them with the frame (issue 18).
struct DetectorConfig {
  double door_saturation = 0.55;   ///< a door frame is at least this saturated (chromaticity: kept by every light)
  double door_value = 0.03;        ///< ... and at least this bright (absolute floor: below it the hue is quantisation)
  double door_value_relative = 0.12;  ///< ... and at least this fraction of the frame's reference brightness
  double hue_tolerance = 20;       ///< degrees either side of the room colour's hue
  double brightness_percentile = 0.9;  ///< the frame's reference brightness: this quantile of its pixels' value
  /// A closed door's pixels: grey (saturation at most black_saturation: black, or black with a
  /// white highlight) and no brighter than the frame's black, the grey values below the widest gap
  /// of the frame's grey-value histogram up to black_value and black_relative x the reference
  /// brightness (black renders near 0 under any light; what is lit lies above a gap).
  double black_value = 0.25;
  double black_relative = 0.45;
  double black_saturation = 0.35;
  double black_any_value = 0.12;   ///< ... or of any saturation up to this value (near black, a hue is camera noise)
  /// The closed-door test (with DoorGeometry): a dark region crossing the horizon by at least
  /// closed_horizon_margin pixels each way; its top edge at a height of the office's door frames
  /// (between closed_top_min x the lowest frame and the highest, m, from the distance its bottom
  /// edge gives, or the other way round), within closed_row_tolerance pixels plus
  /// closed_row_slack x its height; no wider than closed_width_slack x the widest doorway (frame
  /// included: door width x closed_frame_width) at the nearest distance its edges allow; its box
  /// above the horizon at least closed_fill full. Without geometry: the fill test alone.
  double closed_horizon_margin = 1.0;
  double closed_top_min = 0.8;
  double closed_row_tolerance = 2.0;
  double closed_row_slack = 0.15;
  double closed_width_slack = 1.3;
  double closed_frame_width = 1.5;
  double closed_fill = 0.6;
  /// Columns of a region that cross the horizon, apart by fewer than this many that do not (a
  /// highlight, a post's edge seen obliquely), are one door.
  int closed_merge_gap = 4;
  double min_area = 0.002;         ///< smallest blob, as a fraction of the image
  double floor_strip = 0.15;       ///< bottom fraction of the image read as "the floor ahead"
  double floor_saturation_min = 0.12, floor_saturation_max = 0.55;  ///< pale room floors
  /// The corridor floor is greyer than this (its neutral grey reads 0 to 0.02 under camera
  /// noise, box-averaged; the people of the faults read 0.065 and must not pass for it).
  double grey_saturation = 0.045;
  double grey_value_max = 0.75;    ///< ... and darker than this (walls are brighter)
  double floor_majority = 0.5;     ///< share of the strip one class needs to decide
  /// The strip is box-averaged over this many pixels square before its pixels are classified, so
  /// sensor noise on a grey floor does not lift its saturation out of the grey band (1: raw pixels).
  int floor_cell = 5;
  /// A lamp body: the hue of the office's lamp material ± hue_tolerance, at least this saturated
  /// (a white lamp cannot be told from the walls: no lamp class) and less than door_saturation, at
  /// least lamp_value bright (a dark lamp is dim), sought in the top lamp_strip of the image.
  double lamp_saturation = 0.12;
  double lamp_value = 0.10;
  double lamp_strip = 0.5;
  double lamp_lit = 0.75;          ///< a lamp blob at least this bright is alight
  /// People (the faults' walkers, sim/faults.cpp): a pale, barely saturated colour of hue
  /// person_hue ± person_hue_tolerance, saturation in [person_saturation_min, person_saturation_max]
  /// (above the corridor's grey, below the pale room floors; the walls are greyer still), at
  /// least person_value bright, in a blob of at least person_min_area of the image (a person a
  /// few centimetres away fills a good part of the frame; camera noise on the walls makes only
  /// scattered pixels of the band).
  double person_hue = 40;
  double person_hue_tolerance = 15;
  double person_saturation_min = 0.045;
  double person_saturation_max = 0.11;
  double person_value = 0.15;
  double person_min_area = 0.03;
};

struct ClassBand;  // doors.cpp: a class of pixels as bands on the HSV channels

/// What the closed-door test knows of the scene: where the camera is, how big doors are (from the
/// office and robot files, door_geometry(); never from code). A camera_height of 0 means unknown:
/// closed doors are then judged by their fill alone.
struct DoorGeometry {
  double camera_height = 0;     ///< m above the floor
  double camera_pitch = 0;      ///< rad, positive looks up
  double frame_height_min = 0;  ///< m: the lowest and highest door frames of the office
  double frame_height_max = 0;
  double door_width_max = 0;    ///< m: the widest clear opening; 0 = unknown (no width test)
};

/// The geometry of the office's doors (their frames' bounds, their openings) and of the robot's camera.
[[nodiscard]] DoorGeometry door_geometry(const world::OfficeModel& office, const robot::RobotModel& robot);

/// Finds doors by colour. Const after construction: one detector serves many frames and threads.
///
/// Each pixel's classes (a room's door band, black, the corridor's grey, a room's floor band) come
/// from look-up tables on its 8-bit HSV channels, built at construction with cv::inRange on a
/// 0..255 ramp, so a pixel's class is exactly what cv::inRange with the same bounds says
/// (tests/perception/doors_test.cpp checks all 2^24 colours). Frames are classified by their RGB
/// colour directly: the class bits of every 24-bit colour (16 MB per eight classes), worked out
/// through cv::cvtColor and those tables once per red value the first time a frame shows it, and
/// shared by every detector of the process with the same tables. The largest blob is sought only
/// for classes with enough pixels. Scratch buffers are per thread: nothing is allocated per frame.
class DoorDetector {
 public:
  DoorDetector(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics, DetectorConfig config = {},
               DoorGeometry geometry = {});
  /// With the robot's camera and door_geometry(office, robot): the full closed-door test.
  DoorDetector(const world::OfficeModel& office, const robot::RobotModel& robot, DetectorConfig config = {});
  [[nodiscard]] Findings detect(const Image& frame) const;
  /// Works out the classes of every colour now (all 256 slabs of the colour planes) rather than
  /// as frames show them: for benchmarks, which then time frames alone.
  void prepare() const;

  /// The pixel classes detect() reads.
  enum class PixelClass { Door, Closed, CorridorFloor, RoomFloor, Lamp, Person };
  /// The pixels of one class over the whole frame, row-major, 255 in it and 0 elsewhere: a door
  /// band or a floor band of room `room` (an id), black, or the corridor's grey. For looking at
  /// what perception sees (and for its tests). Throws std::invalid_argument for an unknown room.
  [[nodiscard]] std::vector<std::uint8_t> mask(const Image& frame, PixelClass what, int room = 0) const;
  [[nodiscard]] const DetectorConfig& config() const { return config_; }
  [[nodiscard]] const DoorGeometry& geometry() const { return geometry_; }
  /// Hue of each room's colour, degrees, in room order.
  [[nodiscard]] const std::vector<double>& room_hues() const { return hues_; }
  /// The class bits of every colour (index r << 16 | g << 8 | b), one plane per table: the frame
  /// tables', then the floor tables'; filled as frames show their colours (thread-safe; doors.cpp).
  class ColourPlanes;

 private:
  /// Up to eight classes per table: bit c of channel k's entry v says whether value v of HSV
  /// channel k lies in class c's band; a pixel is in class c when all three say so.
  struct ClassTable {
    std::array<std::uint8_t, 256 * 3> lut{};  ///< 1 x 256 x 3 channels (a cv::LUT table)
    int classes = 0;
  };
  static std::vector<ClassTable> make_tables(const std::vector<ClassBand>& classes);
  /// The process's planes for these tables (shared by every detector with the same tables).
  static std::shared_ptr<ColourPlanes> colour_planes(const std::vector<ClassTable>& frame, const std::vector<ClassTable>& floor);
  std::shared_ptr<ColourPlanes> planes_;
  std::vector<int> room_ids_;
  std::vector<double> hues_;
  std::vector<ClassTable> frame_tables_;  ///< classes: each room's door band, black, the people's band, then the lamps' band
  std::size_t closed_class_ = 0;          ///< the frame classes' indices (bit k % 8 of table k / 8): black,
  std::size_t person_class_ = 0;          ///< ... the people's band,
  std::size_t lamp_class_index_ = 0;      ///< ... the lamps' band (when lamp_class_), set where the bands are made
  bool lamp_class_ = false;               ///< the office's lamps have a colour to look for
  double lamp_underside_ = 0;             ///< the lowest lamp body's underside, m
  double lamp_half_depth_ = 0;            ///< half the first lamp body's smaller horizontal side, m
  std::vector<ClassTable> floor_tables_;  ///< classes: the corridor's grey, then each room's floor band
  double focal_px_per_width_ = 0;  ///< focal length / image width
  DetectorConfig config_;
  DoorGeometry geometry_;
  std::vector<std::uint8_t> door_bits_;  ///< per frame table: the bits of its door classes (under the frame's floor)
};

/// Hue in degrees [0, 360), saturation and value in [0, 1] of a linear RGB colour.
void rgb_to_hsv(double r, double g, double b, double& h, double& s, double& v);

}  // namespace officebot::perception
