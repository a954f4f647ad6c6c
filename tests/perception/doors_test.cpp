// Tests engine/perception/src/doors.cpp on frames rendered by render::OsmesaCamera.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "officebot/perception/doors.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/camera_effects.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/generate.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::perception {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rig {
  world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world{office};
  render::OsmesaCamera camera{office};
  DoorDetector detector{office, khepera.camera};

  Findings look(double x, double y, double theta) {
    const Eigen::Isometry3d base = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ());
    return detector.detect(camera.capture(world.scene(), base * khepera.camera_mount, khepera.camera));
  }
};

Rig& rig() {
  static Rig r;
  return r;
}

TEST(Doors, RoomHuesComeFromTheOfficeFile) {
  const auto& hues = rig().detector.room_hues();
  ASSERT_EQ(hues.size(), 4u);
  EXPECT_NEAR(hues[0], 0.0, 0.5);     // red
  EXPECT_NEAR(hues[1], 123.8, 0.5);   // green (0.08, 0.70, 0.12)
  EXPECT_NEAR(hues[2], 231.0, 0.5);   // blue (0.10, 0.22, 0.90)
  EXPECT_NEAR(hues[3], 51.6, 0.5);    // yellow
}

// From the corridor, 0.25 m from each door's wall and 35 mm east or west of the doorway (its
// centre about 9 degrees off the axis, the whole frame in view), facing the wall: the door's
// colour is seen on the side geometry says, with the bearing of its centre within 0.05 rad.
TEST(Doors, EachColourIsSeenWithTheRightBearing) {
  Rig& r = rig();
  for (const auto& door : r.office.doors) {
    const double heading = door.into_room.y() > 0 ? kPi / 2 : -kPi / 2;
    for (double dx : {-0.035, 0.035}) {
      const double x = door.centre.x() + dx, y = door.centre.y() - 0.25 * door.into_room.y();
      const Findings f = r.look(x, y, heading);
      const DoorSighting* s = f.door(door.room);
      ASSERT_NE(s, nullptr) << "room " << door.room << " dx " << dx;
      // Where the doorway's centre really is, relative to the camera's axis (positive left).
      const Eigen::Vector2d cam(x + 0.02 * std::cos(heading), y + 0.02 * std::sin(heading));
      const Eigen::Vector2d to = door.centre - cam;
      const double truth = std::remainder(std::atan2(to.y(), to.x()) - heading, 2 * kPi);
      EXPECT_EQ(s->bearing > 0, truth > 0) << "room " << door.room << " dx " << dx;
      EXPECT_NEAR(s->bearing, truth, 0.05) << "room " << door.room << " dx " << dx;
      // No other room's colour in view.
      EXPECT_EQ(f.doors.size(), 1u) << "room " << door.room;
      EXPECT_TRUE(f.closed.empty());
    }
  }
}

TEST(Doors, AClosedDoorIsSeenAsClosedAndItsColourIsGone) {
  Rig& r = rig();
  r.world.set_door_open(1, false);  // room 2
  const auto& door = r.office.doors[1];
  const Findings f = r.look(door.centre.x() + 0.05, 0.60, kPi / 2);
  r.world.set_door_open(1, true);
  EXPECT_EQ(f.door(2), nullptr);
  ASSERT_EQ(f.closed.size(), 1u);
  EXPECT_GT(f.closed[0].width, 0.4);   // a doorway 0.15 m away fills much of the view
  EXPECT_GT(f.closed[0].bearing, 0.0); // the doorway is to the left (west) of the robot
}

TEST(Doors, APlainWallShowsNoDoor) {
  Rig& r = rig();
  // Facing the corridor's north wall between doors 1 and 2 (x = 0.80), 0.1 m away.
  const Findings f = r.look(0.80, 0.64, kPi / 2);
  EXPECT_TRUE(f.doors.empty());
  EXPECT_TRUE(f.closed.empty());
}

TEST(Doors, TheFloorAheadTellsTheRoom) {
  Rig& r = rig();
  EXPECT_EQ(r.look(0.40, 1.00, 0.0).floor_room, 1);
  EXPECT_EQ(r.look(1.20, 1.00, kPi).floor_room, 2);
  EXPECT_EQ(r.look(0.40, 0.20, 0.0).floor_room, 3);
  EXPECT_EQ(r.look(1.20, 0.20, kPi).floor_room, 4);
  EXPECT_EQ(r.look(0.30, 0.60, 0.0).floor_room, 0);
}

// Issue 15: from just inside a room's doorway, facing out, the floor strip shows the corridor's
// grey through the opening, centred on it: the way out, whichever wall the door is in. Turned
// aside, the grey's bearing points back to the opening; from deeper in the room the strip is the
// room's floor. In the built-in office and in a generated L-shaped one (doors in other walls).
TEST(Doors, TheCorridorIsSeenThroughTheDoorwayFromJustInside) {
  const robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  const world::OfficeModel generated = world::load_office(world::generate_office(
      world::OfficeSpec{6, world::CorridorShape::L, 2}, test::scratch("doors-corridor-ahead") / "office"));
  int doors = 0;
  for (const world::OfficeModel* office : std::array<const world::OfficeModel*, 2>{&rig().office, &generated}) {
    world::World w(*office);
    render::OsmesaCamera camera(*office);
    const DoorDetector detector(*office, khepera.camera);
    const auto look = [&](const Eigen::Vector2d& at, double heading) {
      const Eigen::Isometry3d base =
          Eigen::Translation3d(at.x(), at.y(), 0.0) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ());
      return detector.detect(camera.capture(w.scene(), base * khepera.camera_mount, khepera.camera));
    };
    for (const world::Door& d : office->doors) {
      const double out = std::atan2(-d.into_room.y(), -d.into_room.x());
      const Eigen::Vector2d inside = d.centre + 0.09 * d.into_room;
      const Findings f = look(inside, out);
      EXPECT_GE(f.corridor_share, 0.5) << office->name << " room " << d.room;
      EXPECT_NEAR(f.corridor_bearing, 0.0, 0.05) << office->name << " room " << d.room;
      // Turned 0.3 rad left, the opening lies to the right (negative bearing), and 0.3 rad right.
      const Findings left = look(inside, out + 0.3), right = look(inside, out - 0.3);
      EXPECT_GT(left.corridor_share, 0.0) << office->name << " room " << d.room;
      EXPECT_LT(left.corridor_bearing, -0.05) << office->name << " room " << d.room;
      EXPECT_GT(right.corridor_bearing, 0.05) << office->name << " room " << d.room;
      // From 0.25 m inside, the strip is the room's floor.
      const Findings deep = look(d.centre + 0.25 * d.into_room, out);
      EXPECT_LE(deep.corridor_share, 0.05) << office->name << " room " << d.room;
      EXPECT_EQ(deep.floor_room, d.room) << office->name << " room " << d.room;
      ++doors;
    }
  }
  EXPECT_EQ(doors, 10);
}

// Sensor noise at the perception datasets' low level (read sigma 4, shot gain 0.5) lifts a grey
// pixel's saturation out of the corridor's band in most pixels; the strip, averaged over
// floor_cell pixels square first, still tells every floor, where raw pixels (floor_cell 1) leave
// the corridor undecided.
TEST(Doors, TheFloorAheadHoldsUnderCameraNoise) {
  Rig& r = rig();
  const render::CameraEffects effects = render::parse_effects("gaussian_sigma=4,shot_gain=0.5");
  DetectorConfig raw_config;
  raw_config.floor_cell = 1;
  const DoorDetector raw(r.office, r.khepera.camera, raw_config);
  const struct { double x, y, theta; int room; } views[] = {
      {0.40, 1.00, 0.0, 1}, {1.20, 1.00, kPi, 2}, {0.40, 0.20, 0.0, 3}, {1.20, 0.20, kPi, 4}, {0.30, 0.60, 0.0, 0}};
  int raw_right = 0;
  for (const auto& v : views) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Eigen::Isometry3d base =
          Eigen::Translation3d(v.x, v.y, 0.0) * Eigen::AngleAxisd(v.theta, Eigen::Vector3d::UnitZ());
      Image frame = r.camera.capture(r.world.scene(), base * r.khepera.camera_mount, r.khepera.camera);
      Rng noise(seed);
      render::apply_effects(effects, frame, noise);
      EXPECT_EQ(r.detector.detect(frame).floor_room, v.room) << "room " << v.room << " seed " << seed;
      raw_right += raw.detect(frame).floor_room == v.room ? 1 : 0;
    }
  }
  EXPECT_EQ(r.detector.config().floor_cell, 5);
  EXPECT_EQ(raw_right, 12);  // of 15: the rooms' pale floors hold, the corridor's grey is lost in all three
}

// The people of the faults (sim/faults.cpp: pale beige 0.93, 0.91, 0.87, saturation 0.065, hue
// 40°) are seen as people and are not the corridor's floor, in light or shade: with the grey band
// at saturation 0.08 a person filling the floor strip read as corridor (issue 15: in a room, a
// person ahead made the robot believe it was in the corridor). The corridor's grey (0.55,
// neutral) stays the corridor under the same shading and the camera noise of the faults study,
// though its noisiest, darkest cells now fall out of the narrower band (share >= 0.7, was 0.98).
TEST(Doors, APersonAheadIsSeenAndNotTakenForTheCorridorsFloor) {
  Rig& r = rig();
  const render::CameraEffects effects = render::parse_effects("gaussian_sigma=4,shot_gain=0.5");
  DetectorConfig old_band;
  old_band.grey_saturation = 0.08;
  const DoorDetector old_detector(r.office, r.khepera.camera, old_band);
  const auto uniform = [](double red, double green, double blue, double shade) {
    Image frame(160, 120);
    const double c[3] = {red, green, blue};
    for (std::size_t i = 0; i < frame.rgb.size(); ++i) {
      frame.rgb[i] = static_cast<std::uint8_t>(std::lround(255.0 * shade * c[i % 3]));
    }
    return frame;
  };
  int old_corridor = 0;
  double least_share = 1.0;
  for (const double shade : {0.3, 0.4, 0.5, 0.6, 0.7, 0.8}) {
    const Image person = uniform(0.93, 0.91, 0.87, shade);
    const Findings f = r.detector.detect(person);
    EXPECT_NE(f.floor_room, 0) << "shade " << shade;
    EXPECT_EQ(f.corridor_share, 0.0) << "shade " << shade;
    ASSERT_TRUE(f.person) << "shade " << shade;
    EXPECT_EQ(f.person->area, 160 * 120);
    EXPECT_NEAR(f.person->right - f.person->left, 1.0, 1e-12);
    old_corridor += old_detector.detect(person).floor_room == 0 ? 1 : 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Image grey = uniform(0.55, 0.55, 0.55, std::min(1.0, shade + 0.3));
      Rng noise(seed);
      render::apply_effects(effects, grey, noise);
      const Findings g = r.detector.detect(grey);
      EXPECT_EQ(g.floor_room, 0) << "shade " << shade << " seed " << seed;
      EXPECT_FALSE(g.person) << "shade " << shade << " seed " << seed;  // noise: scattered pixels, no blob
      least_share = std::min(least_share, g.corridor_share);
      EXPECT_GE(old_detector.detect(grey).corridor_share, 0.98) << "shade " << shade << " seed " << seed;
    }
  }
  EXPECT_NEAR(r.detector.config().grey_saturation, 0.045, 1e-12);
  // Each of the six shades (value 0.28 to 0.74, under the grey band's 0.75) was corridor before.
  EXPECT_EQ(old_corridor, 6);
  // Measured: 0.711 at value 0.165 (shade 0.3), 0.95 and more from value 0.33.
  EXPECT_GE(least_share, 0.70);
  EXPECT_LE(least_share, 0.80);
}

// A lamp's body is found by its colour (the office's lamp material) above the horizon, lit or
// dark, with the bearing of its centre; the floors of the same hue below the horizon are not it.
TEST(Doors, ALampIsSeenLitOrDarkWithItsBearing) {
  Rig& r = rig();
  const auto& light = r.office.lights[0];  // room 1's, at (0.18, 1.06), 0.09 m up
  const double x = 0.45, y = 1.00, heading = kPi - 0.1;
  for (const bool on : {true, false}) {
    r.world.set_light_on(0, on);
    const Findings f = r.look(x, y, heading);
    ASSERT_TRUE(f.lamp.has_value()) << on;
    const Eigen::Vector2d cam(x + 0.02 * std::cos(heading), y + 0.02 * std::sin(heading));
    const Eigen::Vector2d to = light.position.head<2>() - cam;
    EXPECT_NEAR(f.lamp->bearing, std::remainder(std::atan2(to.y(), to.x()) - heading, 2 * kPi), 0.03) << on;
    EXPECT_LT(f.lamp->bottom, r.detector.config().lamp_strip) << on;
    EXPECT_NEAR(f.lamp->underside, 0.08, 1e-6) << on;  // the lamp body's underside, from the mesh
    EXPECT_NEAR(f.lamp->half_depth, 0.01, 1e-6) << on;
    EXPECT_EQ(f.lamp->lit, on);
  }
  r.world.set_light_on(0, true);
  // Room 4's floor is yellow like the lamps; looking down at it from the corridor, no lamp.
  EXPECT_FALSE(r.look(1.20, 0.45, -kPi / 2).lamp.has_value());
}

// The same in a generated T office (its lamp colour, heights and room layout from its own files):
// every room's dark lamp is seen from 0.22 m towards the room's middle, with its bearing, and the
// lamps' underside and half size come from its mesh.
TEST(Doors, ADarkLampIsSeenInAGeneratedOffice) {
  const world::OfficeModel office = world::load_office(world::generate_office(
      world::OfficeSpec{5, world::CorridorShape::T, 3}, test::scratch("doors-generated-lamp") / "office"));
  const robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World w(office);
  render::OsmesaCamera camera(office);
  const DoorDetector detector(office, khepera.camera);
  int seen = 0;
  for (std::size_t l = 0; l < office.lights.size(); ++l) {
    w.set_light_on(static_cast<int>(l), false);
    const world::Light& light = office.lights[l];
    const auto& region = office.rooms[static_cast<std::size_t>(office.room_index(light.room))].region;
    const Eigen::Vector2d lamp = light.position.head<2>();
    const Eigen::Vector2d to_middle = (region.center() - lamp).normalized();
    const Eigen::Vector2d at = lamp + 0.22 * to_middle;
    if (!region.contains(at)) continue;
    const double heading = std::atan2(-to_middle.y(), -to_middle.x());
    const Eigen::Isometry3d base =
        Eigen::Translation3d(at.x(), at.y(), 0.0) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ());
    const Findings f = detector.detect(camera.capture(w.scene(), base * khepera.camera_mount, khepera.camera));
    ASSERT_TRUE(f.lamp.has_value()) << "room " << light.room;
    EXPECT_FALSE(f.lamp->lit) << "room " << light.room;
    const Eigen::Vector2d cam = at + 0.02 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    const Eigen::Vector2d to = lamp - cam;
    EXPECT_NEAR(f.lamp->bearing, std::remainder(std::atan2(to.y(), to.x()) - heading, 2 * kPi), 0.03) << light.room;
    EXPECT_NEAR(f.lamp->underside, light.position.z() - f.lamp->half_depth, 1e-4) << light.room;  // a cube about the light
    ++seen;
  }
  EXPECT_GE(seen, 4);
}

// --- the look-up tables against cv::inRange -----------------------------------------------------

// The detector's classes as cv::inRange bands on OpenCV's 8-bit HSV (the detector before it used
// look-up tables): the reference the tables must equal.
cv::Mat reference_band(const cv::Mat& hsv, double hue, double tol, double s_min, double s_max, double v_min, double v_max) {
  const auto sv = [](double x) { return std::clamp(x * 255.0, 0.0, 255.0); };
  double lo = (hue - tol) / 2.0, hi = (hue + tol) / 2.0;
  cv::Mat mask;
  const cv::Scalar lo_s(0, sv(s_min), sv(v_min)), hi_s(180, sv(s_max), sv(v_max));
  if (lo < 0 || hi >= 180) {
    if (lo < 0) lo += 180;
    if (hi >= 180) hi -= 180;
    cv::Mat a, b;
    cv::inRange(hsv, cv::Scalar(lo, lo_s[1], lo_s[2]), cv::Scalar(180, hi_s[1], hi_s[2]), a);
    cv::inRange(hsv, cv::Scalar(0, lo_s[1], lo_s[2]), cv::Scalar(hi, hi_s[1], hi_s[2]), b);
    cv::bitwise_or(a, b, mask);
  } else {
    cv::inRange(hsv, cv::Scalar(lo, lo_s[1], lo_s[2]), cv::Scalar(hi, hi_s[1], hi_s[2]), mask);
  }
  return mask;
}

// Every 24-bit colour once: a 4096 x 4096 frame.
Image all_colours() {
  Image img(4096, 4096);
  for (std::uint32_t c = 0; c < (1u << 24); ++c) {
    img.rgb[3 * c] = static_cast<std::uint8_t>(c >> 16);
    img.rgb[3 * c + 1] = static_cast<std::uint8_t>(c >> 8);
    img.rgb[3 * c + 2] = static_cast<std::uint8_t>(c);
  }
  return img;
}

// The frame of all 2^24 colours has its brightness reference (the 90th percentile of V = max(R, G, B))
// at 247 levels ((248 / 256)^3 = 0.909 is the first cumulative share at or above 0.9), so its door
// floor is max(door_value, door_value_relative x 247) = 29.64 levels: V >= 30.
constexpr double kAllColoursDoorFloor = 30.0 / 255.0;

TEST(Doors, EveryColourIsClassifiedExactlyAsInRangeSaysForEachClass) {
  const DoorDetector& d = rig().detector;
  const DetectorConfig& c = d.config();
  const Image img = all_colours();
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const auto differing = [&](std::vector<std::uint8_t> a, const cv::Mat& b) {
    const cv::Mat m(img.height, img.width, CV_8UC1, a.data());
    cv::Mat diff;
    cv::compare(m, b, diff, cv::CMP_NE);
    return cv::countNonZero(diff);
  };
  const auto& rooms = rig().office.rooms;
  for (std::size_t k = 0; k < rooms.size(); ++k) {
    SCOPED_TRACE("room " + std::to_string(rooms[k].id));
    const double hue = d.room_hues()[k];
    const cv::Mat door = reference_band(hsv, hue, c.hue_tolerance, c.door_saturation, 1.0, kAllColoursDoorFloor, 1.0);
    const cv::Mat floor = reference_band(hsv, hue, c.hue_tolerance, c.floor_saturation_min, c.floor_saturation_max, 0.3, 1.0);
    EXPECT_EQ(differing(d.mask(img, DoorDetector::PixelClass::Door, rooms[k].id), door), 0);
    EXPECT_EQ(differing(d.mask(img, DoorDetector::PixelClass::RoomFloor, rooms[k].id), floor), 0);
    EXPECT_GT(cv::countNonZero(door), 10000);  // the bands are not empty
  }
  cv::Mat black, grey;
  // Black: no brighter than the frame's black and grey: chroma (max - min) at most black_saturation
  // x max (0.35 x 256 = 90 in 256ths), or any chroma up to black_any_value (0.12 x 255 = 31 levels).
  // Every grey value is in this frame, so no gap below the cap: min(black_value, black_relative x
  // 247) = 63.75 levels.
  EXPECT_NEAR(std::min(c.black_value * 255.0, c.black_relative * 247.0), 63.75, 1e-9);
  black = cv::Mat::zeros(img.height, img.width, CV_8UC1);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
      const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
      if (mx <= 31 || (mx <= 63 && (mx - mn) * 256 <= 90 * mx)) black.at<std::uint8_t>(y, x) = 255;
    }
  }
  cv::inRange(hsv, cv::Scalar(0, 0, 0.15 * 255), cv::Scalar(180, c.grey_saturation * 255, c.grey_value_max * 255), grey);
  EXPECT_EQ(differing(d.mask(img, DoorDetector::PixelClass::Closed), black), 0);
  EXPECT_EQ(differing(d.mask(img, DoorDetector::PixelClass::CorridorFloor), grey), 0);
  EXPECT_GT(cv::countNonZero(black), 32 * 32 * 32);  // at least every colour up to 31 levels
  EXPECT_THROW((void)d.mask(img, DoorDetector::PixelClass::Door, 9), std::invalid_argument);
}

// An office of nine rooms: ten frame classes (nine door bands and black) and ten floor classes,
// so two tables each and four colour planes. The ninth room's door band is still exactly what
// cv::inRange says over all 2^24 colours, and a frame painted with its colour shows its door.
TEST(Doors, AnOfficeOfNineRoomsIsClassifiedOverTwoTables) {
  world::OfficeModel office = rig().office;
  office.rooms.clear();
  for (int k = 0; k < 9; ++k) {
    world::Room room;
    room.id = k + 1;
    double r = 0, g = 0, b = 0;
    cv::Mat px(1, 1, CV_8UC3, cv::Scalar(k * 20, 230, 230)), rgb;  // hue 40 k degrees
    cv::cvtColor(px, rgb, cv::COLOR_HSV2RGB);
    r = rgb.at<cv::Vec3b>(0, 0)[0] / 255.0, g = rgb.at<cv::Vec3b>(0, 0)[1] / 255.0, b = rgb.at<cv::Vec3b>(0, 0)[2] / 255.0;
    room.colour = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
    office.rooms.push_back(room);
  }
  const DoorDetector d(office, rig().khepera.camera);
  ASSERT_EQ(d.room_hues().size(), 9u);
  EXPECT_NEAR(d.room_hues()[8], 320.0, 1.0);
  const DetectorConfig& c = d.config();
  const Image img = all_colours();
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  std::vector<std::uint8_t> mask = d.mask(img, DoorDetector::PixelClass::Door, 9);
  const cv::Mat got(img.height, img.width, CV_8UC1, mask.data());
  const cv::Mat want = reference_band(hsv, d.room_hues()[8], c.hue_tolerance, c.door_saturation, 1.0, kAllColoursDoorFloor, 1.0);
  cv::Mat diff;
  cv::compare(got, want, diff, cv::CMP_NE);
  EXPECT_EQ(cv::countNonZero(diff), 0);
  EXPECT_GT(cv::countNonZero(want), 10000);
  std::vector<std::uint8_t> floor9 = d.mask(img, DoorDetector::PixelClass::RoomFloor, 9);
  const cv::Mat floor_got(img.height, img.width, CV_8UC1, floor9.data());
  const cv::Mat floor_want =
      reference_band(hsv, d.room_hues()[8], c.hue_tolerance, c.floor_saturation_min, c.floor_saturation_max, 0.3, 1.0);
  cv::compare(floor_got, floor_want, diff, cv::CMP_NE);
  EXPECT_EQ(cv::countNonZero(diff), 0);

  // A grey 160 x 120 frame with room 9's colour in columns 100..119, rows 20..79: its door, centred
  // at column 109.5 (bearing atan((0.5 - 110 / 160) / f) with f = 0.5 / tan(fov / 2)).
  Image frame(160, 120);
  const cv::Vec3b colour = [&] {
    cv::Mat px(1, 1, CV_8UC3, cv::Scalar(160, 230, 230)), out;
    cv::cvtColor(px, out, cv::COLOR_HSV2RGB);
    return out.at<cv::Vec3b>(0, 0);
  }();
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      const bool door = x >= 100 && x < 120 && y >= 20 && y < 80;
      for (int k = 0; k < 3; ++k) frame.rgb[3 * (y * 160 + x) + k] = door ? colour[k] : 110;
    }
  }
  const Findings f = d.detect(frame);
  ASSERT_EQ(f.doors.size(), 1u);
  EXPECT_EQ(f.doors[0].room, 9);
  EXPECT_EQ(f.doors[0].area, 20 * 60);
  const double focal = 0.5 / std::tan(0.5 * rig().khepera.camera.horizontal_fov);
  EXPECT_NEAR(f.doors[0].bearing, std::atan2(0.5 - 110.0 / 160.0, focal), 1e-9);
  EXPECT_EQ(f.floor_room, 0);  // grey 110: the corridor
}

// Issue 18: closed doors under other light, by what they are (a dark region standing on the floor
// line, of a door frame's height for its distance), with the scene's geometry from the office and
// robot files.
struct LitRig {
  world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world{office};
  DoorDetector detector{office, khepera};

  Image frame(const std::string& preset, const std::string& background, double x, double y, double theta) {
    render::OsmesaCamera camera(office, render::choose_lighting(office, preset, background));
    const Eigen::Isometry3d base = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ());
    return camera.capture(world.scene(), base * khepera.camera_mount, khepera.camera);
  }
};

// The scene's geometry comes from the files: the camera 45 mm up, pitched 5 degrees down
// (khepera2.yaml), the door frames 0.10 m high and 0.14 m wide openings (office.yaml's mesh).
TEST(Doors, TheClosedDoorTestTakesItsGeometryFromTheOfficeAndRobotFiles) {
  const LitRig r;
  const DoorGeometry& g = r.detector.geometry();
  EXPECT_NEAR(g.camera_height, 0.045, 1e-9);
  EXPECT_NEAR(g.camera_pitch, -5.0 * kPi / 180.0, 1e-9);
  EXPECT_NEAR(g.frame_height_min, 0.10, 1e-6);
  EXPECT_NEAR(g.frame_height_max, 0.10, 1e-6);
  EXPECT_NEAR(g.door_width_max, 0.14, 1e-6);
  EXPECT_EQ(DoorDetector(r.office, r.khepera.camera).geometry().camera_height, 0.0);  // without: unknown
}

// Two closed doors in one frame (pose 528 of `frames --poses random --count 1000 --seed 1`: doors 0
// and 1 closed, at bearings 0.250 and -0.399 rad, 4,853 and 371 pixels) are both reported, largest
// first, with their bearings, under today's light and under a headlight with a
// black sky. Today's detector reported one black blob per frame: the second door was never seen.
TEST(Doors, TwoClosedDoorsInOneFrameAreBothFound) {
  LitRig r;
  r.world.set_door_open(0, false);
  r.world.set_door_open(1, false);
  for (const auto& [preset, background] : {std::pair<std::string, std::string>{"default", ""}, {"headlight", "black"}}) {
    SCOPED_TRACE(preset + " " + background);
    const Findings f = r.detector.detect(r.frame(preset, background, 0.383806, 0.512304, 0.728738));
    ASSERT_EQ(f.closed.size(), 2u);
    // Door 0 is cut by the image's left edge: its visible part's centre lies 0.04 rad off the doorway's.
    EXPECT_NEAR(f.closed[0].bearing, 0.250, 0.05);
    EXPECT_NEAR(f.closed[1].bearing, -0.399, 0.03);
    EXPECT_GT(f.closed[0].area, f.closed[1].area);
  }
}

// A black background above the walls is no closed door: down the corridor with every door open,
// under today's light and a headlight, nothing closed is reported though a third of the frame is
// black (today's detector took the sky for a closed door in every such frame), and the open doors
// in view are still seen.
TEST(Doors, ABlackSkyIsNotAClosedDoor) {
  LitRig r;
  for (const std::string preset : {"default", "headlight"}) {
    SCOPED_TRACE(preset);
    const Image img = r.frame(preset, "black", 0.30, 0.60, 0.0);
    int black = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) black += img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2] == 0 ? 1 : 0;
    EXPECT_GT(black, 160 * 120 / 5);
    const Findings f = r.detector.detect(img);
    EXPECT_TRUE(f.closed.empty());
    EXPECT_GE(f.doors.size(), 2u);
  }
}

// Under a quarter of the light (dim) the open doors keep their colour's hue and saturation but fall
// below today's fixed brightness floor (0.20): the floor is now the frame's own (0.12 of its 90th
// percentile), so each door seen from the corridor, facing its wall, is found with the bearing it
// has under today's light (within 0.01 rad). Today's detector found none of them.
TEST(Doors, OpenDoorsAreFoundUnderADimLight) {
  LitRig r;
  int found = 0;
  for (const auto& door : r.office.doors) {
    const double heading = door.into_room.y() > 0 ? kPi / 2 : -kPi / 2;
    const Eigen::Vector2d at = door.centre - 0.25 * door.into_room;
    const Findings bright = r.detector.detect(r.frame("default", "", at.x(), at.y(), heading));
    const Findings dim = r.detector.detect(r.frame("dim", "", at.x(), at.y(), heading));
    const DoorSighting* a = bright.door(door.room);
    const DoorSighting* b = dim.door(door.room);
    ASSERT_NE(a, nullptr) << door.room;
    ASSERT_NE(b, nullptr) << door.room;
    EXPECT_NEAR(b->bearing, a->bearing, 0.01) << door.room;
    ++found;
  }
  EXPECT_EQ(found, 4);
}

}  // namespace
}  // namespace officebot::perception
