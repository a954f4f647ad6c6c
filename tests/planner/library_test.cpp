// The behaviour library: decomposition of command types, `use`, and load errors with their lines.
#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

// A LoadError's line and message (the test fails if nothing is thrown).
template <class F>
std::pair<int, std::string> load_error(F&& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return {e.mark().line, e.message()};
  }
  ADD_FAILURE() << "no LoadError";
  return {0, ""};
}

TEST(Library, ShippedDeliveryIsFetchThenBring) {
  const BehaviourLibrary lib = shipped_library();
  EXPECT_EQ(lib.version(), 1);
  EXPECT_EQ(lib.types(), (std::vector<std::string>{"bring", "deliver", "fetch"}));
  const std::vector<SubTask> d = lib.expand("deliver");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "fetch");
  EXPECT_EQ(d[0].modules, (std::vector<ModuleStep>{{Module::GoToRoom, RoomRef::Departure, FindMode::Fetch},
                                                   {Module::FindObjects, RoomRef::Departure, FindMode::Fetch}}));
  EXPECT_EQ(d[1].name, "bring");
  EXPECT_EQ(d[1].modules, (std::vector<ModuleStep>{{Module::GoToRoom, RoomRef::Destination, FindMode::Fetch},
                                                   {Module::FindObjects, RoomRef::Destination, FindMode::Deliver}}));
  EXPECT_TRUE(d[0].picks());
  EXPECT_FALSE(d[0].drops());
  EXPECT_TRUE(d[1].drops());
  EXPECT_TRUE(lib.expand("teleport").empty());
}

TEST(Library, DefineAddsReplacesOrRefuses) {
  BehaviourLibrary lib = shipped_library();
  CommandTypeDef twice{"deliver-twice", {{"deliver", {}, {}}, {"deliver", {}, {}}}, {}};
  EXPECT_FALSE(lib.define(twice).has_value());
  EXPECT_EQ(lib.version(), 2);
  EXPECT_EQ(lib.expand("deliver-twice").size(), 4u);
  // fetch -> deliver-twice -> deliver -> fetch would be a cycle: refused, library unchanged.
  CommandTypeDef bad{"fetch", {{"deliver-twice", {}, {}}}, {}};
  EXPECT_EQ(lib.define(bad), "cycle in the library: deliver -> fetch -> deliver-twice -> deliver");
  EXPECT_EQ(lib.version(), 2);
  EXPECT_EQ(lib.expand("fetch").size(), 1u);
  CommandTypeDef unknown{"x", {{"nothing", {}, {}}}, {}};
  EXPECT_EQ(lib.define(unknown), "command type 'x' uses 'nothing', which is not in the library");
}

TEST(Library, UnknownModuleNamesItsLine) {
  const auto [line, msg] = load_error([] {
    (void)BehaviourLibrary::parse(R"(format: officebot-library/1
version: 1
commands:
  deliver:
    subtasks:
      - name: fetch
        modules:
          - {module: grab, room: departure}
)",
                                  "bad.yaml");
  });
  EXPECT_EQ(line, 8);
  EXPECT_EQ(msg, "unknown module 'grab' (the planner schedules: go-to-room, find-objects)");
}

TEST(Library, CycleNamesItsLine) {
  const auto [line, msg] = load_error([] {
    (void)BehaviourLibrary::parse(R"(format: officebot-library/1
version: 1
commands:
  a:
    subtasks:
      - use: b
  b:
    subtasks:
      - use: a
)",
                                  "cycle.yaml");
  });
  EXPECT_EQ(line, 9);
  EXPECT_EQ(msg, "cycle in the library: a -> b -> a");
}

TEST(Library, OtherErrorsNameTheirLines) {
  auto parse = [](const std::string& body) {
    return [body] {
      (void)BehaviourLibrary::parse("format: officebot-library/1\nversion: 1\ncommands:\n" + body, "l.yaml");
    };
  };
  auto [l1, m1] = load_error(parse("  a:\n    subtasks:\n      - use: fetch\n"));
  EXPECT_EQ(l1, 6);
  EXPECT_EQ(m1, "command type 'a' uses 'fetch', which is not in the library");
  auto [l2, m2] =
      load_error(parse("  a:\n    subtasks:\n      - name: s\n        modules:\n"
                       "          - {module: find-objects, mode: fetch, room: departure}\n"));
  EXPECT_EQ(l2, 8);
  EXPECT_EQ(m2, "find-objects in departure must come after go-to-room departure in the same sub-task");
  auto [l3, m3] =
      load_error(parse("  a:\n    subtasks:\n      - name: s\n        modules:\n"
                       "          - {module: find-objects, mode: grab, room: departure}\n"));
  EXPECT_EQ(l3, 8);
  EXPECT_EQ(m3, "unknown find-objects mode 'grab' (expected fetch or deliver)");
  auto [l4, m4] =
      load_error(parse("  a:\n    subtasks:\n      - name: s\n        modules:\n"
                       "          - {module: go-to-room, room: kitchen}\n"));
  EXPECT_EQ(l4, 8);
  EXPECT_EQ(m4, "unknown room reference 'kitchen' (expected departure or destination)");
  auto [l5, m5] = load_error(parse("  a:\n    subtasks: []\n"));
  EXPECT_EQ(l5, 5);
  EXPECT_EQ(m5, "command type 'a' has no sub-tasks");
  auto [l6, m6] =
      load_error([] { (void)BehaviourLibrary::parse("format: officebot-library/2\nversion: 1\n", "v.yaml"); });
  EXPECT_EQ(l6, 1);
  EXPECT_EQ(m6, "format version 2 is not supported (this build reads version 1)");
}

}  // namespace
}  // namespace officebot::planner::test
