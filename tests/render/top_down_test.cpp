// The top-down figure (render/top_down.*): floors in their room colours, doors in theirs,
// trajectories, markers and the world -> pixel mapping; write_png (render/png.*).
#include <gtest/gtest.h>

#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

using Eigen::Vector2d;
using test::builtin_office;

TopDownFigure& figure() {
  static TopDownFigure f(builtin_office());
  return f;
}

const std::uint8_t* pixel_at(const Image& image, const Vector2d& p) {
  return image.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

world::Rgb part_colour(const std::string& node) {
  return builtin_office().parts[static_cast<std::size_t>(builtin_office().part_index(node))].colour;
}

// 500 px per metre, 40 px margins, a 220 px legend: the built-in office (walls to their outer
// faces, -0.01 .. 1.61 x -0.01 .. 1.21 m) maps to a 1110 x 690 image.
TEST(TopDownView, MapsTheOfficeAt500PixelsPerMetre) {
  const TopDownView& view = figure().view();
  EXPECT_EQ(view.width(), 40 + 810 + 40 + 220);
  EXPECT_EQ(view.height(), 40 + 610 + 40);
  const Vector2d nw = view.to_pixel({-0.01, 1.21});
  EXPECT_NEAR(nw.x(), 40.0, 1e-3);
  EXPECT_NEAR(nw.y(), 40.0, 1e-3);
  const Vector2d p = view.to_pixel({0.8, 0.6});
  EXPECT_NEAR(p.x(), 40.0 + 0.81 * 500.0, 1e-3);
  EXPECT_NEAR(p.y(), 40.0 + 0.61 * 500.0, 1e-3);
  EXPECT_NEAR((view.to_world(p) - Vector2d(0.8, 0.6)).norm(), 0.0, 1e-9);
}

// The pixel at each room's centre shows that room's floor colour (unshaded), and the
// corridor's centre the corridor floor's.
TEST(TopDownFigure, RoomCentresShowTheirFloorColour) {
  const Image image = figure().render({});
  write_png(image, test::scratch("top-down-empty") / "office.png");
  for (const auto& room : builtin_office().rooms) {
    ASSERT_FALSE(room.floor_nodes.empty());
    const auto* p = pixel_at(image, figure().view().to_pixel(room.region.center()));
    EXPECT_LE(test::channel_error(p, part_colour(room.floor_nodes.front())), 2) << room.name;
  }
  EXPECT_LE(test::channel_error(pixel_at(image, figure().view().to_pixel({0.8, 0.6})), part_colour("floor_corridor")), 2);
}

// From above, a doorway shows its lintel: the door colour while open, black once closed.
TEST(TopDownFigure, DoorsShowTheirColourAndBlackWhenClosed) {
  world::SceneState closed;
  closed.door_open.assign(builtin_office().doors.size(), false);
  const Image open_image = figure().render({});
  const Image closed_image = figure().render({}, closed);
  write_png(closed_image, test::scratch("top-down-closed") / "office.png");
  for (const auto& door : builtin_office().doors) {
    const Vector2d at = figure().view().to_pixel(door.centre);
    EXPECT_LE(test::channel_error(pixel_at(open_image, at), part_colour(door.frame_node)), 2) << "room " << door.room;
    EXPECT_LE(test::channel_error(pixel_at(closed_image, at), world::Rgb{}), 2) << "room " << door.room;
  }
}

// A trajectory passes through the pixels of its points (and its segments' midpoints) in its
// colour; a pixel 10 px beside the line is not in it.
TEST(TopDownFigure, TrajectoryIsDrawnThroughItsPoints) {
  Trajectory t;
  t.label = "room 2 -> room 1";
  t.colour = {0.85f, 0.10f, 0.55f};
  t.points = {{0.10, 0.60}, {0.40, 0.62}, {0.70, 0.58}, {1.05, 0.60}, {1.05, 0.90}};
  const Image image = figure().render({t}, "trajectory");
  write_png(image, test::scratch("top-down-trajectory") / "figure.png");
  const TopDownView& view = figure().view();
  for (std::size_t i = 1; i + 1 < t.points.size(); ++i)
    EXPECT_LE(test::channel_error(pixel_at(image, view.to_pixel(t.points[i])), t.colour), 2) << "point " << i;
  for (std::size_t i = 0; i + 1 < t.points.size(); ++i)
    EXPECT_LE(test::channel_error(pixel_at(image, view.to_pixel(0.5 * (t.points[i] + t.points[i + 1]))), t.colour), 2)
        << "segment " << i;
  const Vector2d beside = view.to_pixel({0.25, 0.61}) + Vector2d(0, 10);
  EXPECT_GT(test::channel_error(pixel_at(image, beside), t.colour), 60);
}

// With segment colours, each segment has its own colour (a later issue colours by module).
TEST(TopDownFigure, SegmentColoursColourEachSegment) {
  Trajectory t;
  t.label = "by module";
  t.colour = {0.1f, 0.1f, 0.1f};
  t.points = {{0.10, 0.55}, {0.50, 0.55}, {0.90, 0.65}, {1.30, 0.65}};
  t.segment_colours = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.6f, 0.9f}, {0.5f, 0.2f, 0.8f}};
  const Image image = figure().render({t});
  write_png(image, test::scratch("top-down-segments") / "figure.png");
  for (std::size_t i = 0; i < t.segment_colours.size(); ++i) {
    const Vector2d mid = figure().view().to_pixel(0.5 * (t.points[i] + t.points[i + 1]));
    EXPECT_LE(test::channel_error(pixel_at(image, mid), t.segment_colours[i]), 2) << "segment " << i;
  }
  t.segment_colours.pop_back();
  EXPECT_THROW((void)figure().render({t}), std::invalid_argument);
}

// The start is a circle and the end a square of marker_size (14 px) at the first and last
// points: both centres are in the trajectory's colour; 0.4 * 14 px off along a diagonal is
// inside the square but outside the circle (0.57 * 14 > 0.5 * 14).
TEST(TopDownFigure, StartAndEndMarkersAtTheEnds) {
  Trajectory t;
  t.label = "markers";
  t.colour = {0.2f, 0.7f, 0.3f};
  t.points = {{0.30, 0.52}, {0.60, 0.52}, {1.20, 0.68}};
  const Image image = figure().render({t});
  const TopDownView& view = figure().view();
  const double m = TopDownOptions{}.marker_size;
  const Vector2d start = view.to_pixel(t.points.front()), end = view.to_pixel(t.points.back());
  EXPECT_LE(test::channel_error(pixel_at(image, start), t.colour), 2);
  EXPECT_LE(test::channel_error(pixel_at(image, end), t.colour), 2);
  const Vector2d diagonal(0.4 * m, -0.4 * m);  // up and right: away from the line at both ends
  EXPECT_LE(test::channel_error(pixel_at(image, end + diagonal), t.colour), 2);
  EXPECT_GT(test::channel_error(pixel_at(image, start + diagonal), t.colour), 60);
  // Outline: just outside the square's edge is the dark outline.
  const auto* edge = pixel_at(image, end + Vector2d(0.5 * m + 0.75, 0.0));
  EXPECT_LT(test::hsv(edge).v, 0.25);
}

// write_png writes the image atomically (no temporary left beside it) and reads back equal.
TEST(WritePng, RoundTripsAndLeavesNoTemporary) {
  Image image(7, 5);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 37 % 256);
  const auto dir = test::scratch("write-png");
  write_png(image, dir / "sub" / "a.png");
  const Image back = read_png(dir / "sub" / "a.png");
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, image.rgb);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_png(Image{}, dir / "empty.png"), std::runtime_error);
}

}  // namespace
}  // namespace officebot::render
