// Tests of engine/behaviour/src/module_set.cpp: arbitration between modules, parameter binding,
// and the shipped modules' choices along the paper's task sequences.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "officebot/behaviour/module_set.hpp"

namespace officebot::behaviour {
namespace {

// The shipped set as an episode assembles it for the built-in office: go-to-room's room parameter
// (domain: rooms) takes the office's room ids, here 1..4.
ModuleSet paper_set() {
  ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  set.set_domain("rooms", {"1", "2", "3", "4"});
  return set;
}

/// The winning module's and behaviour's names ("" when none).
std::pair<std::string, std::string> winner(const ModuleSet& set, const Decision& d) {
  if (!d.module) return {"", ""};
  return {set.module(*d.module).name(), set.module(*d.module).network.behaviour(*d.behaviour).name};
}

// Stuck (perception's `stuck`), even with an obstacle in front: the escape module's rule comes
// first and its one behaviour drives towards the open side.
TEST(Arbitration, EscapePreemptsWhenStuck) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "2"}});
  const Decision& d = set.step(set.vocabulary().propositions.table({"in-corridor", "obstacle-front", "stuck"}));
  EXPECT_EQ(winner(set, d), std::make_pair(std::string("escape"), std::string("escape")));
  ASSERT_TRUE(d.rule);
  EXPECT_EQ(*d.rule, 0u);
  EXPECT_EQ(d.why, "stuck: escape preempts");
  // Not stuck: escape has nothing executable and avoid-obstacles wins as before.
  const Decision& e = set.step(set.vocabulary().propositions.table({"in-corridor", "obstacle-front"}));
  EXPECT_EQ(winner(set, e), std::make_pair(std::string("avoid-obstacles"), std::string("turn-from-front")));
}

TEST(Arbitration, AvoidObstaclesPreemptsWhenAnObstacleIsInFront) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "2"}});
  const Decision& d = set.step(set.vocabulary().propositions.table({"in-corridor", "door-seen", "obstacle-front"}));
  EXPECT_EQ(winner(set, d), std::make_pair(std::string("avoid-obstacles"), std::string("turn-from-front")));
  ASSERT_TRUE(d.rule);
  EXPECT_EQ(*d.rule, 1u);
  EXPECT_EQ(d.why, "an obstacle is near: avoid-obstacles preempts");
  EXPECT_EQ(d.task, set.find("go-to-room"));
  // The task module still chose (and lost): centre-door.
  ASSERT_TRUE(d.task_behaviour);
  EXPECT_EQ(set.module(*d.task).network.behaviour(*d.task_behaviour).name, "centre-door");
  // turn-from-front drives turn at +4 rad/s.
  ASSERT_NE(d.action, nullptr);
  EXPECT_EQ(set.vocabulary().primitives[d.action->primitive].name, "turn");
  EXPECT_DOUBLE_EQ(d.action->parameters.at(0), 4.0);
}

TEST(Arbitration, TheActiveTaskModuleActsWhenThePathIsClear) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "2"}});
  const Decision& d = set.step(set.vocabulary().propositions.table({"in-corridor", "door-seen"}));
  EXPECT_EQ(winner(set, d), std::make_pair(std::string("go-to-room"), std::string("centre-door")));
  EXPECT_EQ(*d.rule, 2u);
  EXPECT_EQ(d.why, "the active task module acts");
  EXPECT_EQ(set.vocabulary().primitives[d.action->primitive].name, "approach_bearing");
  EXPECT_EQ(d.action->parameters, (std::vector<double>{0.0, 0.0, 6.0, 0.0}));  // target door, speed 0, gain 6, no centring
  EXPECT_EQ(set.bindings()[0], (Binding{"room", "2"}));
}

TEST(Arbitration, NavigateServesWhenTheTaskDelegates) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "3"}});
  const Decision& d = set.step(set.vocabulary().propositions.table({"in-corridor", "wall-right"}));
  EXPECT_EQ(winner(set, d), std::make_pair(std::string("navigate"), std::string("follow-wall")));
  EXPECT_EQ(*d.rule, 3u);
  EXPECT_EQ(d.why, "the task module delegates to navigate");
  EXPECT_EQ(set.module(*d.task).network.behaviour(*d.task_behaviour).name, "find-door");
}

TEST(Arbitration, NavigateServesWhenTheTaskSelectsNothing) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "1"}});
  // In another room: nothing of go-to-room is executable; navigate leaves the room.
  const Decision& d = set.step(set.vocabulary().propositions.table({}));
  EXPECT_FALSE(d.task_behaviour);
  EXPECT_EQ(winner(set, d), std::make_pair(std::string("navigate"), std::string("leave-room")));
  EXPECT_EQ(*d.rule, 4u);
  set.deactivate();
  const Decision& e = set.step(set.vocabulary().propositions.table({"in-corridor"}));
  EXPECT_FALSE(e.task);
  EXPECT_EQ(winner(set, e), std::make_pair(std::string("navigate"), std::string("follow-wall")));
  EXPECT_EQ(*e.rule, 4u);
}

TEST(Arbitration, NoRuleFiringMeansStop) {
  // A set whose only rule is about avoid-obstacles decides nothing without an obstacle.
  ModuleSet strict = parse_module_set(R"(format: officebot-network/1
kind: module-set
name: strict
propositions: propositions.yaml
primitives: primitives.yaml
modules:
  - {module: avoid_obstacles.yaml, role: common}
arbitration:
  - {module: avoid-obstacles, when: selects}
)",
                                      "strict.yaml", test::networks_dir());
  const Decision& none = strict.step(strict.vocabulary().propositions.table({"in-corridor"}));
  EXPECT_FALSE(none.module);
  EXPECT_EQ(none.action, nullptr);
  EXPECT_FALSE(none.rule);
  EXPECT_EQ(none.why, "");
}

// above-threshold differs from selects: when avoid-obstacles selects only after lowering θ, the
// task module wins. Here avoid's θ is 10 while its behaviour reaches 1 + 1.5 = 2.5.
TEST(Arbitration, AboveThresholdIgnoresSelectionsThatNeededLowering) {
  const std::string text = R"(format: officebot-network/1
kind: module-set
name: inline
propositions: propositions.yaml
primitives: primitives.yaml
modules:
  - {module: go_to_room.yaml, role: task}
  - {module: navigate.yaml, role: common}
  - role: common
    module:
      name: avoid
      goal: [path-clear]
      selection: {threshold: 10}
      behaviours:
        - {name: turn-away, preconditions: [obstacle-front], add: [path-clear], action: {primitive: turn, speed: 4}}
arbitration:
  - {module: avoid, when: above-threshold}
  - {module: task, when: selects}
  - {module: avoid, when: selects}
)";
  ModuleSet set = parse_module_set(text, "inline.yaml", test::networks_dir());
  set.set_domain("rooms", {"1", "2", "3", "4"});
  set.activate("go-to-room", {{"room", "4"}});
  const Decision& d = set.step(set.vocabulary().propositions.table({"in-corridor", "door-seen", "obstacle-front"}));
  EXPECT_EQ(winner(set, d).first, "go-to-room");
  EXPECT_EQ(*d.rule, 1u);
  EXPECT_EQ(set.report(*set.find("avoid")).reductions, 14);  // 10·0.9^14 ≈ 2.29 < 2.5
  EXPECT_EQ(d.why, "task selects");
}

TEST(Binding, ActivateChecksEveryParameter) {
  ModuleSet set = paper_set();
  EXPECT_THROW(set.activate("go-to-room"), std::invalid_argument);                            // missing
  EXPECT_THROW(set.activate("go-to-room", {{"room", "5"}}), std::invalid_argument);           // not an office room
  EXPECT_THROW(set.activate("go-to-room", {{"room", "two"}}), std::invalid_argument);         // not an integer
  EXPECT_THROW(set.activate("go-to-room", {{"room", "2"}, {"speed", "1"}}), std::invalid_argument);  // unknown
  EXPECT_THROW(set.activate("find-objects", {{"mode", "steal"}}), std::invalid_argument);     // not a label
  EXPECT_THROW(set.activate("navigate"), std::invalid_argument);                              // common
  EXPECT_THROW(set.activate("fly"), std::invalid_argument);
  set.activate("find-objects", {{"mode", "deliver"}});
  EXPECT_EQ(set.active_task(), set.find("find-objects"));
}

TEST(ModuleSetState, CopiesShareTheModelAndOwnTheirState) {
  ModuleSet a = paper_set();
  a.activate("go-to-room", {{"room", "2"}});
  ModuleSet b = a;
  b.activate("find-objects", {{"mode", "fetch"}});
  a.step(a.vocabulary().propositions.table({"in-corridor", "door-seen"}));
  EXPECT_EQ(&a.module(0), &b.module(0));
  EXPECT_EQ(a.active_task(), a.find("go-to-room"));
  EXPECT_EQ(b.active_task(), b.find("find-objects"));
  EXPECT_TRUE(a.report(0).selected);
  EXPECT_FALSE(b.report(0).selected);  // b never stepped
}

struct Scene {
  std::vector<std::string_view> truths;
  const char* module;
  const char* behaviour;
};

void expect_sequence(ModuleSet& set, const std::vector<Scene>& scenes) {
  for (const Scene& s : scenes) {
    PropositionTable t(set.vocabulary().propositions.size());
    for (auto name : s.truths) t.set(set.vocabulary().propositions.id(name), true);
    const Decision& d = set.step(t);
    EXPECT_EQ(winner(set, d), std::make_pair(std::string(s.module), std::string(s.behaviour)))
        << "when " << ::testing::PrintToString(s.truths);
  }
}

// The situations a run of "go to room k" passes through, and what the modules choose.
TEST(ShippedModules, GoToRoomFollowsTheDoorSequence) {
  ModuleSet set = paper_set();
  set.activate("go-to-room", {{"room", "2"}});
  expect_sequence(set, {
                           {{}, "navigate", "leave-room"},
                           {{"in-corridor"}, "navigate", "follow-wall"},
                           {{"in-corridor", "wall-left"}, "navigate", "follow-wall"},
                           {{"in-corridor", "obstacle-left"}, "avoid-obstacles", "turn-from-left"},
                           {{"in-corridor", "door-seen"}, "go-to-room", "centre-door"},
                           {{"in-corridor", "door-seen", "door-centred"}, "go-to-room", "approach-door"},
                           {{"in-corridor", "door-seen", "door-centred", "door-near"}, "go-to-room", "pass-door"},
                           {{"door-centred", "door-near", "door-passed", "in-room"}, "go-to-room", "enter-room"},
                           {{"in-room"}, "go-to-room", "enter-room"},
                       });
}

TEST(ShippedModules, FindObjectsFetches) {
  ModuleSet set = paper_set();
  set.activate("find-objects", {{"mode", "fetch"}});
  expect_sequence(set, {
                           {{"in-room"}, "find-objects", "search-light"},
                           {{"in-room", "light-seen"}, "find-objects", "face-light"},
                           {{"in-room", "light-seen", "light-ahead"}, "find-objects", "follow-light"},
                           {{"in-room", "light-seen", "under-light"}, "find-objects", "approach-object"},
                           {{"in-room", "light-seen", "under-light", "object-near"}, "find-objects", "lower-arm"},
                           {{"in-room", "light-seen", "under-light", "object-near", "arm-down"}, "find-objects", "grip"},
                       });
}

TEST(ShippedModules, FindObjectsDelivers) {
  ModuleSet set = paper_set();
  set.activate("find-objects", {{"mode", "deliver"}});
  expect_sequence(set, {
                           {{"in-room", "object-held"}, "find-objects", "search-light"},
                           {{"in-room", "object-held", "light-seen", "light-ahead"}, "find-objects", "follow-light"},
                           {{"in-room", "object-held", "light-seen", "under-light"}, "find-objects", "release"},
                       });
}

// Regression (any office, not one office): go-to-room's room is the office's room ids, whatever
// their number. A five-room office accepts room 5; room 9 is refused with the office's rooms.
TEST(Binding, TheRoomDomainIsTheOfficesRoomIds) {
  ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  const Module& go = set.module(*set.find("go-to-room"));
  ASSERT_EQ(go.parameters.size(), 1u);
  EXPECT_EQ(go.parameters[0].domain, "rooms");
  // Unfilled: no office told the set its rooms, so no room is accepted.
  EXPECT_NE(set.refusal("go-to-room", {{"room", "1"}}).value_or("").find("domain 'rooms' not filled"), std::string::npos);
  set.set_domain("rooms", {"1", "2", "3", "4", "5"});
  EXPECT_EQ(set.refusal("go-to-room", {{"room", "5"}}), std::nullopt);
  set.activate("go-to-room", {{"room", "5"}});
  ASSERT_EQ(set.bindings().size(), 1u);
  EXPECT_EQ(set.bindings()[0].value, "5");
  EXPECT_EQ(set.refusal("go-to-room", {{"room", "9"}}).value_or(""),
            "parameter 'room' of 'go-to-room' must be one of the office's rooms (1, 2, 3, 4, 5), got '9'");
  try {
    set.activate("go-to-room", {{"room", "9"}});
    FAIL() << "room 9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "parameter 'room' of 'go-to-room' must be one of the office's rooms (1, 2, 3, 4, 5), got '9'");
  }
  // Ids need not be 1..N: an office numbering its rooms 10, 20 and 30.
  set.set_domain("rooms", {"10", "20", "30"});
  EXPECT_EQ(set.refusal("go-to-room", {{"room", "20"}}), std::nullopt);
  EXPECT_TRUE(set.refusal("go-to-room", {{"room", "2"}}).has_value());
  EXPECT_THROW(set.set_domain("floors", {"1"}), std::invalid_argument);
  // The monolithic set's go-to-room declares the same domain.
  ModuleSet mono = load_module_set(test::networks_dir() / "monolithic.yaml");
  mono.set_domain("rooms", {"1", "2", "3", "4", "5"});
  EXPECT_EQ(mono.refusal("go-to-room", {{"room", "5"}}), std::nullopt);
  EXPECT_TRUE(mono.refusal("go-to-room", {{"room", "6"}}).has_value());
}

}  // namespace
}  // namespace officebot::behaviour
