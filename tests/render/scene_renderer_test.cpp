// The scene renderer (render/scene_renderer.*) on tiny offices written inline: material
// colours, the lighting model's numbers, doors, lamps and objects following the scene state.
#include <gtest/gtest.h>

#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using world::PartRole;
using world::Rgb;

constexpr Rgb kFloor{0.5f, 0.25f, 0.125f};
constexpr Rgb kFrame{0.1f, 0.7f, 0.2f};
constexpr Rgb kLampBody{1.0f, 0.9f, 0.6f};
constexpr Rgb kObject{0.2f, 0.3f, 0.9f};

// A 1 x 1 m floor; one door (frame at x 0.30..0.40, its panel beside it at 0.45..0.55, both
// 10 cm high, closed at the start); one light with a lamp body at (0.2, 0.2); one object, a
// 4 cm cube at (0.8, 0.8).
world::OfficeModel tiny_office() {
  world::OfficeModel office;
  office.name = "tiny";
  office.parts.push_back(test::floor_part(kFloor));
  office.parts.push_back(test::box_part("frame", PartRole::DoorFrame, 0, kFrame, {0.30f, 0.50f, 0}, {0.40f, 0.55f, 0.1f}));
  office.parts.push_back(test::box_part("panel", PartRole::DoorPanel, 0, {0, 0, 0}, {0.45f, 0.50f, 0}, {0.55f, 0.55f, 0.1f}));
  office.parts.push_back(test::box_part("lamp", PartRole::Lamp, 0, kLampBody, {0.18f, 0.18f, 0.08f}, {0.22f, 0.22f, 0.1f}));
  office.parts.push_back(test::box_part("object", PartRole::Object, 0, kObject, {0.78f, 0.78f, 0}, {0.82f, 0.82f, 0.04f}));
  world::Door door;
  door.open = false;
  office.doors.push_back(door);
  world::Light light;
  light.position = {0.2, 0.2, 0.09};
  office.lights.push_back(light);
  world::Object object;
  object.part = 4;
  object.position = {0.8, 0.8, 0};
  office.objects.push_back(object);
  test::finish(office);
  return office;
}

const robot::CameraIntrinsics kIntrinsics{320, 240};
const Eigen::Isometry3d kAbove = test::camera_looking_down({0.5, 0.5, 1.0});

const std::uint8_t* seen(const Image& image, const Vector3d& world_point) {
  const auto p = project_to_pixel(kAbove, kIntrinsics, world_point);
  EXPECT_TRUE(p);
  return image.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
}

// The grey light a surface facing up gets from the default lighting without lamps.
float upward_light(const Lighting& l) {
  return l.ambient + l.overhead * (0.5f + 0.5f * l.overhead_direction.normalized().z());
}

// Unshaded (Lighting::flat), a surface shows exactly its material colour.
TEST(SceneRenderer, FlatLightingShowsMaterialColours) {
  OsmesaCamera camera(tiny_office(), Lighting::flat());
  world::SceneState open;
  open.door_open = {true};
  const Image image = camera.capture(open, kAbove, kIntrinsics);
  write_png(image, test::scratch("scene-flat") / "above.png");
  EXPECT_LE(test::channel_error(seen(image, {0.6, 0.3, 0}), kFloor), 1);
  EXPECT_LE(test::channel_error(seen(image, {0.35, 0.525, 0.1}), kFrame), 1);
  EXPECT_LE(test::channel_error(seen(image, {0.8, 0.8, 0.04}), kObject), 1);
  EXPECT_LE(test::channel_error(seen(image, {0.2, 0.2, 0.1}), kLampBody), 1);
}

// Default lighting: an upward face gets ambient + overhead (0.5 + 0.5 n.d) = 0.55 + 0.45 *
// (0.5 + 0.5 * 0.960) = 0.991 (far from the lamp its term is below half a grey level here).
TEST(SceneRenderer, UpwardFacesGetAmbientPlusOverhead) {
  OsmesaCamera camera(tiny_office());
  world::SceneState dark;
  dark.light_on = {false};
  const Image image = camera.capture(dark, kAbove, kIntrinsics);
  const float light = upward_light(camera.renderer().lighting());
  EXPECT_NEAR(light, 0.991f, 0.001f);
  EXPECT_LE(test::channel_error(seen(image, {0.6, 0.3, 0}), kFloor, light), 1);
}

// A lamp 5 cm above the centre of a 10 x 10 cm floor tile lights its four corners alike:
// 0.35 * cos(54.7 deg) / (1 + 0.0075 / 0.12^2) = 0.1328 more light on top of 0.991; with the
// light off the tile drops back to 0.991.
TEST(SceneRenderer, PointLightAddsItsFalloffTerm) {
  world::OfficeModel office;
  office.parts.push_back(test::floor_part({0.4f, 0.4f, 0.4f}, 0.1f));
  for (auto& p : office.parts[0].positions) p += Vector3f(0.45f, 0.45f, 0);
  world::Light light;
  light.position = {0.5, 0.5, 0.05};
  office.lights.push_back(light);
  test::finish(office);
  OsmesaCamera camera(office);
  const Lighting& l = camera.renderer().lighting();
  const double d2 = 3 * 0.05 * 0.05;
  const double term = l.lamp_gain * (0.05 / std::sqrt(d2)) / (1 + d2 / (l.lamp_radius * l.lamp_radius));
  EXPECT_NEAR(term, 0.1328, 0.0005);
  world::SceneState on, off;
  off.light_on = {false};
  const Image lit = camera.capture(on, kAbove, kIntrinsics);
  const Image dark = camera.capture(off, kAbove, kIntrinsics);
  const float base = upward_light(l);
  EXPECT_LE(test::channel_error(seen(lit, {0.5, 0.5, 0}), {0.4f, 0.4f, 0.4f}, base + static_cast<float>(term)), 1);
  EXPECT_LE(test::channel_error(seen(dark, {0.5, 0.5, 0}), {0.4f, 0.4f, 0.4f}, base), 1);
}

// Light brighter than the colour can hold scales the colour as a whole: the hue stays.
TEST(SceneRenderer, OverbrightColoursKeepTheirHue) {
  world::OfficeModel office;
  const Rgb orange{0.9f, 0.45f, 0.1f};
  office.parts.push_back(test::floor_part(orange));
  test::finish(office);
  Lighting bright;
  bright.ambient = 2.0f;
  OsmesaCamera camera(office, bright);
  const Image image = camera.capture({}, kAbove, kIntrinsics);
  const auto* p = seen(image, {0.5, 0.5, 0});
  EXPECT_EQ(p[0], 255);
  EXPECT_LT(test::hue_distance(test::hsv(p).h, test::hsv(orange).h), 1.0);
}

// Door 0 closed: frame and panel black. Open: the frame in its colour, the panel gone (the
// floor shows where it stood). An empty SceneState means the model's start state (closed).
TEST(SceneRenderer, DoorsFollowTheSceneState) {
  OsmesaCamera camera(tiny_office(), Lighting::flat());
  world::SceneState open, closed;
  open.door_open = {true};
  closed.door_open = {false};
  const Image o = camera.capture(open, kAbove, kIntrinsics);
  const Image c = camera.capture(closed, kAbove, kIntrinsics);
  const Image start = camera.capture({}, kAbove, kIntrinsics);
  write_png(c, test::scratch("scene-doors") / "closed.png");
  const Vector3d frame(0.35, 0.525, 0.1), panel(0.50, 0.525, 0.1), panel_floor(0.50, 0.525, 0.0);
  EXPECT_LE(test::channel_error(seen(o, frame), kFrame), 1);
  EXPECT_LE(test::channel_error(seen(o, panel_floor), kFloor), 1);
  EXPECT_LE(test::channel_error(seen(c, frame), {}), 0);
  EXPECT_LE(test::channel_error(seen(c, panel), {}), 0);
  EXPECT_EQ(start.rgb, c.rgb);
}

// A lit lamp is emissive (its colour, unshaded); a dark one is shaded at lamp_off (0.35) of it.
TEST(SceneRenderer, LampsAreEmissiveWhileOn) {
  OsmesaCamera camera(tiny_office());
  world::SceneState on, off;
  off.light_on = {false};
  const Image lit = camera.capture(on, kAbove, kIntrinsics);
  const Image dark = camera.capture(off, kAbove, kIntrinsics);
  const Lighting& l = camera.renderer().lighting();
  EXPECT_LE(test::channel_error(seen(lit, {0.2, 0.2, 0.1}), kLampBody, l.lamp_emission), 1);
  EXPECT_LE(test::channel_error(seen(dark, {0.2, 0.2, 0.1}), kLampBody, l.lamp_off * upward_light(l)), 1);
}

// Objects are drawn where object_motion puts them (here 60 cm west of their mesh place).
TEST(SceneRenderer, ObjectsFollowTheirMotion) {
  OsmesaCamera camera(tiny_office(), Lighting::flat());
  world::SceneState moved;
  moved.object_motion = {Eigen::Isometry3d(Eigen::Translation3d(-0.6, 0.0, 0.0))};
  const Image image = camera.capture(moved, kAbove, kIntrinsics);
  EXPECT_LE(test::channel_error(seen(image, {0.2, 0.8, 0.04}), kObject), 1);
  EXPECT_LE(test::channel_error(seen(image, {0.8, 0.8, 0.0}), kFloor), 1);
  EXPECT_EQ(camera.renderer().triangle_count(), 2u + 4 * 12u);
}

// The renderer recomputes only what changed between frames: going back to a state gives the
// same bytes as before, and a state reached through changes the same bytes as a fresh renderer.
TEST(SceneRenderer, StateChangesAreExactlyUndone) {
  const world::OfficeModel office = tiny_office();
  world::SceneState a, b;
  a.door_open = {true};
  b.door_open = {false};
  b.light_on = {false};
  b.object_motion = {Eigen::Isometry3d(Eigen::Translation3d(-0.3, -0.1, 0.0) * Eigen::AngleAxisd(0.4, Vector3d::UnitZ()))};
  OsmesaCamera camera(office);
  const Image a1 = camera.capture(a, kAbove, kIntrinsics);
  const Image b1 = camera.capture(b, kAbove, kIntrinsics);
  const Image a2 = camera.capture(a, kAbove, kIntrinsics);
  OsmesaCamera fresh(office);
  const Image b2 = fresh.capture(b, kAbove, kIntrinsics);
  EXPECT_NE(a1.rgb, b1.rgb);
  EXPECT_EQ(a1.rgb, a2.rgb);
  EXPECT_EQ(b1.rgb, b2.rgb);
  // Only the object moves: one object's vertices are recomputed, the rest stays as it was.
  world::SceneState c = a;
  c.object_motion = b.object_motion;
  const Image c1 = camera.capture(c, kAbove, kIntrinsics);
  const Image c2 = OsmesaCamera(office).capture(c, kAbove, kIntrinsics);
  EXPECT_EQ(c1.rgb, c2.rgb);
}


// Bodies added at run time (SceneState::obstacles) are drawn where their pose puts them, in
// their colour (flat lighting: exactly), a box and an upright cylinder; the floor around them
// and the frame without them are untouched.
TEST(SceneRenderer, ObstaclesAreDrawnAtTheirPoses) {
  OsmesaCamera camera(tiny_office(), Lighting::flat());
  world::SceneState scene;
  scene.door_open = {true};
  const Image bare = camera.capture(scene, kAbove, kIntrinsics);
  constexpr Rgb kBox{0.8f, 0.78f, 0.74f}, kPerson{0.93f, 0.91f, 0.87f};
  world::SceneObstacle box;
  box.shape = world::SceneObstacle::Shape::Box;
  box.pose = Eigen::Translation3d(0.6, 0.3, 0.03);
  box.half_extents = {0.02, 0.10, 0.03};
  box.colour = kBox;
  world::SceneObstacle person;
  person.shape = world::SceneObstacle::Shape::Cylinder;
  person.pose = Eigen::Translation3d(0.3, 0.8, 0.06);
  person.half_extents = {0.02, 0.02, 0.06};
  person.colour = kPerson;
  scene.obstacles = {box, person};
  const Image with = camera.capture(scene, kAbove, kIntrinsics);
  EXPECT_LE(test::channel_error(seen(with, {0.6, 0.38, 0.06}), kBox), 1);    // the box's top, near its north end
  EXPECT_LE(test::channel_error(seen(with, {0.3, 0.8, 0.12}), kPerson), 1);  // the cylinder's top
  EXPECT_LE(test::channel_error(seen(with, {0.6, 0.45, 0}), kFloor), 1);     // 5 cm past the box's end: floor
  EXPECT_LE(test::channel_error(seen(with, {0.35, 0.8, 0}), kFloor), 1);     // 3 cm beside the cylinder's rim
  // Moved by its pose: the cylinder 0.1 m east.
  scene.obstacles[1].pose = Eigen::Translation3d(0.4, 0.8, 0.06);
  const Image moved = camera.capture(scene, kAbove, kIntrinsics);
  EXPECT_LE(test::channel_error(seen(moved, {0.4, 0.8, 0.12}), kPerson), 1);
  EXPECT_LE(test::channel_error(seen(moved, {0.3, 0.8, 0}), kFloor), 1);
  // Without obstacles the frame is the bare one, byte for byte.
  scene.obstacles.clear();
  EXPECT_EQ(camera.capture(scene, kAbove, kIntrinsics).rgb, bare.rgb);
}

}  // namespace
}  // namespace officebot::render
