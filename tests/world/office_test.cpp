// Tests engine/world/src/office.cpp: the office loader (assimp meshes + YAML semantics).
#include <gtest/gtest.h>

#include <regex>

#include "officebot/core/error.hpp"
#include "officebot/world/office.hpp"
#include "support/paths.hpp"

namespace officebot::world {
namespace {

using test::asset;

TEST(Office, BuiltInOfficeHasFourRoomsWithDoorsLightsAndObjects) {
  const OfficeModel office = load_office(asset("office/office.yaml"));
  ASSERT_EQ(office.rooms.size(), 4u);
  ASSERT_EQ(office.doors.size(), 4u);
  ASSERT_EQ(office.lights.size(), 4u);
  ASSERT_EQ(office.objects.size(), 4u);
  // Outer walls: 1.6 x 1.2 m between centre lines, 20 mm thick, 0.10 m high (door frames flush).
  EXPECT_NEAR(office.bounds.min().x(), -0.01, 1e-5);
  EXPECT_NEAR(office.bounds.max().x(), 1.61, 1e-5);
  EXPECT_NEAR(office.bounds.max().y(), 1.21, 1e-5);
  EXPECT_NEAR(office.bounds.max().z(), 0.10, 1e-5);
  // Doorways 0.14 m wide, centred where the generator put them, opening north (rooms 1, 2) or south.
  EXPECT_NEAR(office.doors[0].width, 0.14, 1e-5);
  EXPECT_NEAR(office.doors[0].centre.x(), 0.55, 1e-5);
  EXPECT_NEAR(office.doors[0].centre.y(), 0.75, 1e-5);
  EXPECT_NEAR(office.doors[0].into_room.y(), 1.0, 1e-12);
  EXPECT_NEAR(office.doors[2].into_room.y(), -1.0, 1e-12);
  // The room colour is its door frame's material: room 1 red.
  EXPECT_NEAR(office.rooms[0].colour.r, 0.85f, 1e-4);
  EXPECT_NEAR(office.rooms[0].colour.g, 0.08f, 1e-4);
  // Objects: 8 mm radius, 20 mm tall cylinders under their room's light.
  EXPECT_NEAR(office.objects[0].radius, 0.008, 1e-4);
  EXPECT_NEAR(office.objects[0].height, 0.02, 1e-5);
  EXPECT_NEAR(office.objects[0].position.x(), office.lights[0].position.x(), 1e-4);
  EXPECT_EQ(office.room_at({0.4, 1.0}), 1);
  EXPECT_EQ(office.room_at({1.2, 0.2}), 4);
  EXPECT_EQ(office.room_at({0.8, 0.6}), 0);
  ASSERT_NE(office.start("corridor"), nullptr);
  EXPECT_NEAR(office.start("room-1")->pose.z(), -M_PI / 2, 1e-12);
}

TEST(Office, ObjAndGltfVariantsLoadToTheSameGeometry) {
  const OfficeModel obj = load_office(asset("office/office.yaml"));
  const OfficeModel gltf = load_office(asset("office/office-gltf.yaml"));
  ASSERT_EQ(obj.parts.size(), gltf.parts.size());
  EXPECT_TRUE(obj.bounds.min().isApprox(gltf.bounds.min(), 1e-5f));
  EXPECT_TRUE(obj.bounds.max().isApprox(gltf.bounds.max(), 1e-5f));
  std::size_t triangles = 0;
  for (const auto& part : obj.parts) {
    const int j = gltf.part_index(part.node);
    ASSERT_GE(j, 0) << part.node;
    const MeshPart& other = gltf.parts[j];
    EXPECT_EQ(part.indices.size(), other.indices.size()) << part.node;
    EXPECT_LT((part.bounds.min() - other.bounds.min()).norm(), 1e-5f) << part.node;
    EXPECT_LT((part.bounds.max() - other.bounds.max()).norm(), 1e-5f) << part.node;
    EXPECT_NEAR(part.colour.r, other.colour.r, 1e-4f) << part.node;
    EXPECT_NEAR(part.colour.b, other.colour.b, 1e-4f) << part.node;
    EXPECT_EQ(part.role, other.role) << part.node;
    triangles += part.indices.size() / 3;
  }
  EXPECT_EQ(triangles, 650u);
  for (std::size_t d = 0; d < obj.doors.size(); ++d) {
    EXPECT_LT((obj.doors[d].centre - gltf.doors[d].centre).norm(), 1e-5);
  }
}

// Writes a variant of the built-in office's YAML (the mesh referenced by its absolute path).
class BadOffice : public ::testing::Test {
 protected:
  std::string base() const {
    std::string text = test::read_file(asset("office/office.yaml"));
    return std::regex_replace(text, std::regex("file: office.obj"), "file: " + asset("office/office.obj").string());
  }
  std::string load_error(const std::string& text) {
    const auto dir = test::scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto file = test::write_file(dir / "office.yaml", text);
    try {
      load_office(file);
    } catch (const LoadError& e) {
      mark_ = e.mark();
      return e.message();
    }
    return "(no error)";
  }
  static std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  static int line_of(const std::string& text, const std::string& needle) {
    const auto at = text.find(needle);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
  SourceMark mark_;
};

TEST_F(BadOffice, MalformedYamlNamesTheLine) {
  const std::string text = replace(base(), "floor: [floor_room2]", "floor: [floor_room2");
  EXPECT_EQ(load_error(text).rfind("malformed YAML", 0), 0u);
  EXPECT_GT(mark_.line, line_of(text, "floor: [floor_room2") - 1);
}

TEST_F(BadOffice, UnknownNodeName) {
  const std::string text = replace(base(), "frame: door3_frame", "frame: door3_frme");
  EXPECT_EQ(load_error(text), "unknown mesh node 'door3_frme' (not in the mesh file)");
  EXPECT_EQ(mark_.line, line_of(text, "door3_frme"));
}

TEST_F(BadOffice, MissingMesh) {
  const std::string text = replace(base(), asset("office/office.obj").string(), "no-such-office.obj");
  EXPECT_NE(load_error(text).find("no-such-office.obj' not found"), std::string::npos);
  EXPECT_EQ(mark_.line, line_of(text, "no-such-office.obj"));
}

TEST_F(BadOffice, RoomWithoutDoor) {
  const std::string text = replace(base(), "    door: {frame: door2_frame, panel: door2_panel, open: true}\n", "");
  EXPECT_EQ(load_error(text), "room 2 has no door (expected a 'door' with 'frame' and 'panel' nodes)");
  EXPECT_EQ(mark_.line, line_of(text, "- id: 2") );
}

TEST_F(BadOffice, OverlappingRooms) {
  const std::string text = replace(base(), "region: {min: [0.8, 0.75], max: [1.6, 1.2]}", "region: {min: [0.7, 0.75], max: [1.6, 1.2]}");
  EXPECT_EQ(load_error(text), "room 2 overlaps room 1 (regions must not overlap)");
  EXPECT_EQ(mark_.line, line_of(text, "min: [0.7, 0.75]"));
}

TEST_F(BadOffice, NonFiniteNumber) {
  const std::string text = replace(base(), "position: [1.44, 1.07, 0.09]", "position: [1.44, .nan, 0.09]");
  EXPECT_EQ(load_error(text), "expected a finite number for position, got '.nan'");
  EXPECT_EQ(mark_.line, line_of(text, ".nan"));
}

TEST_F(BadOffice, UnknownKeyAndWrongFormat) {
  EXPECT_EQ(load_error(replace(base(), "name: built-in office", "nme: built-in office")),
            "unknown key 'nme' (expected one of: format, name, mesh, corridor, rooms, starts, lighting)");
  EXPECT_EQ(load_error(replace(base(), "format: officebot-office/1", "format: officebot-office/7")),
            "format version 7 is not supported (this build reads version 1)");
}

TEST_F(BadOffice, MissingYamlFile) {
  try {
    load_office(test::scratch("missing") / "nothing.yaml");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.message(), "cannot read the file (missing or not readable)");
  }
}

}  // namespace
}  // namespace officebot::world
