// Tests of engine/behaviour/src/loader.cpp: every shipped file loads with the expected content,
// and every kind of mistake is reported with its file, line and column.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "fixtures.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/core/error.hpp"

namespace officebot::behaviour {
namespace {

std::set<std::string> names(const Network& net) {
  std::set<std::string> out;
  for (const Behaviour& b : net.behaviours()) out.insert(b.name);
  return out;
}

TEST(ShippedFiles, PaperSetLoadsWithItsFourModulesAndEscape) {
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  EXPECT_EQ(set.name(), "paper");
  ASSERT_EQ(set.modules().size(), 5u);
  const struct { const char* name; ModuleRole role; std::size_t behaviours; } expected[] = {
      {"go-to-room", ModuleRole::Task, 5},
      {"find-objects", ModuleRole::Task, 7},
      {"navigate", ModuleRole::Common, 3},
      {"avoid-obstacles", ModuleRole::Common, 4},
      {"escape", ModuleRole::Common, 1},
  };
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(set.module(i).name(), expected[i].name);
    EXPECT_EQ(set.module(i).role, expected[i].role);
    EXPECT_EQ(set.module(i).network.size(), expected[i].behaviours);
    EXPECT_EQ(set.module(i).network.params().variant, Variant::Paper);
  }
  EXPECT_EQ(set.rules().size(), 6u);
  EXPECT_EQ(set.rules()[0].when, RuleCondition::AboveThreshold);
  EXPECT_EQ(set.rules()[1].when, RuleCondition::AboveThreshold);
  EXPECT_EQ(set.rules()[2].module, ArbitrationRule::kActiveTask);
  const Module& go = set.module(0);
  ASSERT_EQ(go.parameters.size(), 1u);
  EXPECT_EQ(go.parameters[0].name, "room");
  EXPECT_EQ(go.parameters[0].domain, "rooms");  // the office's room ids, filled per episode
  EXPECT_EQ(go.network.goal(), (Goal{set.vocabulary().propositions.id("at-goal-room")}));
  EXPECT_DOUBLE_EQ(go.network.params().selection.threshold, 0.5);
  EXPECT_EQ(go.network.params().paper.rounds, 2);
}

TEST(ShippedFiles, GoToRoomLinksAreDerivedAsDesigned) {
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  const Network& go = set.module(0).network;
  const auto& v = set.vocabulary().propositions;
  // find-door → centre-door, approach-door (door-seen); centre-door → approach-door, pass-door
  // (door-centred); approach-door → pass-door (door-near); pass-door → enter-room (in-room).
  const std::vector<SuccessorLink> successors{{0, 1, {v.id("door-seen")}},    {0, 2, {v.id("door-seen")}},
                                              {1, 2, {v.id("door-centred")}}, {1, 3, {v.id("door-centred")}},
                                              {2, 3, {v.id("door-near")}},    {3, 4, {v.id("in-room")}}};
  EXPECT_EQ(std::vector(go.successor_links().begin(), go.successor_links().end()), successors);
  // pass-door deletes in-corridor, find-door's precondition.
  const std::vector<ConflictorLink> conflictors{{0, 3, {v.id("in-corridor")}}};
  EXPECT_EQ(std::vector(go.conflictor_links().begin(), go.conflictor_links().end()), conflictors);
}

TEST(ShippedFiles, MonolithicHasTheUnionOfTheModulesBehaviours) {
  const ModuleSet paper = load_module_set(test::networks_dir() / "paper.yaml");
  const ModuleSet mono = load_module_set(test::networks_dir() / "monolithic.yaml");
  std::set<std::string> expected;
  std::size_t links = 0;
  for (const Module& m : paper.modules()) {
    for (const Behaviour& b : m.network.behaviours()) {
      if (!b.action.delegates()) expected.insert(b.name);  // find-door hands over to navigate
    }
    links += m.network.links();
  }
  EXPECT_EQ(expected.size(), 19u);
  // The flat network twice, under the task modules' names; one rule, no common modules.
  ASSERT_EQ(mono.modules().size(), 2u);
  EXPECT_EQ(mono.rules().size(), 1u);
  const auto& v = mono.vocabulary().propositions;
  const struct {
    const char* name;
    Goal goal;
    PropositionList done;
    const char* parameter;
  } want[] = {
      {"go-to-room", {v.id("at-goal-room"), v.id("path-clear"), v.id("moving")}, {v.id("at-goal-room")}, "room"},
      {"find-objects", {v.id("object-handled"), v.id("path-clear"), v.id("moving")}, {v.id("object-handled")}, "mode"},
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const Module& m = mono.module(k);
    SCOPED_TRACE(m.name());
    EXPECT_EQ(m.name(), want[k].name);
    EXPECT_EQ(m.role, ModuleRole::Task);
    EXPECT_EQ(names(m.network), expected);
    EXPECT_EQ(m.network.size(), 19u);
    EXPECT_EQ(m.network.goal(), want[k].goal);
    EXPECT_EQ(m.sub_goal(), want[k].done);
    // Only the parameter the module declares: the merged one of the other task module is left out.
    ASSERT_EQ(m.parameters.size(), 1u);
    EXPECT_EQ(m.parameters[0].name, want[k].parameter);
    // One network has links across the former modules' borders: more than the modules' together.
    EXPECT_GT(m.network.links(), links);
    // Merged behaviours keep the lines of their own files.
    EXPECT_NE(m.behaviour_marks[0].file.find("go_to_room.yaml"), std::string::npos);
  }
  // In the modular set a module is done with its goal.
  EXPECT_EQ(paper.module(*paper.find("go-to-room")).sub_goal(), Goal{v.id("at-goal-room")});
}

TEST(ModuleFiles, DoneWhenNeedsPropositionsOfTheVocabulary) {
  const auto vocab = test::shipped_vocabulary();
  const std::string head =
      "format: officebot-network/1\nkind: module\nname: m\ngoal: [path-clear]\nbehaviours:\n"
      "  - {name: b, add: [path-clear], action: {primitive: stop}}\n";
  try {
    (void)parse_module(head + "done_when: [no-such]\n", "m.yaml", vocab);
    FAIL() << "an unknown proposition in done_when was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no-such"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_module(head + "done_when: []\n", "m.yaml", vocab), LoadError);
  const Module m = parse_module(head + "done_when: [in-room]\n", "m.yaml", vocab);
  EXPECT_EQ(m.sub_goal(), PropositionList{vocab->propositions.id("in-room")});
}

TEST(ModuleFiles, OverridesSetEveryModulesWeightsAndRefuseOutOfRange) {
  NetworkOverrides o;
  o.goal = 3.0;
  o.threshold = 0.25;
  o.successor = 0.2;
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml", o);
  for (const Module& m : set.modules()) {
    SCOPED_TRACE(m.name());
    EXPECT_DOUBLE_EQ(m.network.params().paper.goal, 3.0);
    EXPECT_DOUBLE_EQ(m.network.params().paper.successor, 0.2);
    EXPECT_DOUBLE_EQ(m.network.params().selection.threshold, 0.25);
    EXPECT_DOUBLE_EQ(m.network.params().paper.environment, 1.0);  // the file's
  }
  NetworkOverrides bad;
  bad.conflictor = 1.5;
  try {
    (void)load_module_set(test::networks_dir() / "paper.yaml", bad);
    FAIL() << "conflictor 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper.conflictor must be in [0, 1], got 1.5"), std::string::npos) << e.what();
  }
}

TEST(ShippedFiles, EveryModuleFileLoadsAlone) {
  const auto vocab = test::shipped_vocabulary();
  EXPECT_EQ(vocab->propositions.size(), 27u);
  EXPECT_EQ(vocab->primitives.size(), 10u);
  for (const char* file : {"go_to_room.yaml", "find_objects.yaml", "navigate.yaml", "avoid_obstacles.yaml", "escape.yaml"}) {
    const Module m = load_module(test::networks_dir() / file, vocab);
    EXPECT_FALSE(m.network.goal().empty()) << file;
    EXPECT_EQ(m.behaviour_marks.size(), m.network.size()) << file;
  }
}

TEST(ShippedFiles, VariantOverrideSwitchesEveryModuleToMaes) {
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml", Variant::Maes);
  for (const Module& m : set.modules()) {
    EXPECT_EQ(m.network.params().variant, Variant::Maes) << m.name();
    EXPECT_DOUBLE_EQ(m.network.params().selection.threshold, 45.0) << m.name();
    EXPECT_EQ(m.network.params().selection.max_reductions, 1) << m.name();
  }
}

TEST(InlineModules, ParseFromAString) {
  const Module m = parse_module(R"(format: officebot-network/1
kind: module
name: tiny
variant: maes
maes: {pi: 5}
goal: [g]
behaviours:
  - {name: go, preconditions: [p], add: [g], activation: 2, action: {primitive: act, x: 3, side: right}}
  - {name: wait, add: [g], action: {primitive: act}}
)",
                                "tiny.yaml", test::tiny_vocabulary());
  EXPECT_EQ(m.name(), "tiny");
  EXPECT_EQ(m.network.params().variant, Variant::Maes);
  EXPECT_DOUBLE_EQ(m.network.params().maes.pi, 5.0);
  EXPECT_DOUBLE_EQ(m.network.params().maes.phi, 20.0);  // default
  const Behaviour& go = m.network.behaviour(0);
  EXPECT_DOUBLE_EQ(go.activation, 2.0);
  EXPECT_EQ(go.action.parameters, (std::vector<double>{3.0, 1.0}));
  EXPECT_EQ(m.network.behaviour(1).action.parameters, (std::vector<double>{1.0, 0.0}));  // defaults x 1, side left
  EXPECT_EQ(m.behaviour_marks[1].line, 9);
}

/// The message a module text's load throws.
std::string module_error(const std::string& text) {
  try {
    (void)parse_module(text, "m.yaml", test::tiny_vocabulary());
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

const char* kHead = "format: officebot-network/1\nkind: module\nname: m\ngoal: [g]\n";  // lines 1-4

TEST(LoaderErrors, UnknownProposition) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    preconditions: [p, qq]
    add: [g]
    action: {primitive: idle}
)"),
            "m.yaml:7:24: unknown proposition 'qq' in 'preconditions' of 'a' (not declared in tiny-propositions.yaml)");
}

TEST(LoaderErrors, BehaviourWithoutAction) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
  - name: b
    add: [g]
    action: {primitive: idle}
)"),
            "m.yaml:6:5: behaviour 'a' has no action (give 'action: {primitive: NAME, ...}' or 'action: {delegate: MODULE}')");
}

TEST(LoaderErrors, UnknownPrimitive) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
    action: {primitive: fly, x: 1}
)"),
            "m.yaml:8:25: unknown primitive 'fly' in the action of 'a' (tiny-primitives.yaml declares: act, idle)");
}

TEST(LoaderErrors, UnknownParameter) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
    action: {primitive: act, y: 2}
)"),
            "m.yaml:8:30: unknown parameter 'y' of primitive 'act' (its parameters: x, side)");
}

TEST(LoaderErrors, ParameterOutOfRangeOrNotALabel) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
    action: {primitive: act, x: 11}
)"),
            "m.yaml:8:33: 'x' = 11 is out of range: expected a number in [0, 10]");
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
    action: {primitive: act, side: up}
)"),
            "m.yaml:8:36: 'side' of primitive 'act' cannot be 'up' (one of: left, right)");
}

TEST(LoaderErrors, DuplicateBehaviourName) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - name: a
    add: [g]
    action: {primitive: idle}
  - name: a
    add: [g]
    action: {primitive: idle}
)"),
            "m.yaml:9:11: duplicate behaviour name 'a' (first at m.yaml:6:11)");
}

TEST(LoaderErrors, GoalNoBehaviourCanAchieve) {
  EXPECT_EQ(module_error(R"(format: officebot-network/1
kind: module
name: m
goal: [g, h]
behaviours:
  - name: a
    add: [g]
    action: {primitive: idle}
)"),
            "m.yaml:4:11: goal 'h' of module 'm' cannot be achieved: no behaviour's add list contains it");
}

TEST(LoaderErrors, WeightOutOfRange) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(paper:
  environment: 1.0
  successor: 1.5
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)"),
            "m.yaml:7:14: 'successor' = 1.5 is out of range: expected a number in [0, 1]");
  EXPECT_EQ(module_error(std::string(kHead) + R"(selection: {reduction: 1.0}
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)"),
            "m.yaml:5:24: 'reduction' = 1 is out of range: expected a number in [0.001, 0.999]");
  EXPECT_EQ(module_error(std::string(kHead) + R"(paper: {rounds: 0}
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)"),
            "m.yaml:5:17: 'rounds' = 0 is out of range: expected an integer in [1, 100]");
}

TEST(LoaderErrors, ParameterDomains) {
  const Module m = parse_module(std::string(kHead) + R"(parameters:
  - {name: room, domain: rooms}
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)", "m.yaml", test::tiny_vocabulary());
  ASSERT_EQ(m.parameters.size(), 1u);
  EXPECT_EQ(m.parameters[0].domain, "rooms");
  EXPECT_EQ(module_error(std::string(kHead) + R"(parameters:
  - {name: room, domain: floors}
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)"),
            "m.yaml:6:26: unknown parameter domain 'floors' (expected rooms)");
  EXPECT_EQ(module_error(std::string(kHead) + R"(parameters:
  - {name: room, domain: rooms, min: 1, max: 4}
behaviours:
  - {name: a, add: [g], action: {primitive: idle}}
)"),
            "m.yaml:6:5: a module parameter has one of 'min'/'max', 'values' or 'domain'");
}

TEST(LoaderErrors, MalformedYaml) {
  const std::string message = module_error(std::string(kHead) + "behaviours:\n  - {name: a, add: [g\n");
  EXPECT_EQ(message.rfind("m.yaml:7:", 0), 0u) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
}

TEST(LoaderErrors, UnknownKeyAndWrongKind) {
  EXPECT_EQ(module_error(std::string(kHead) + R"(behaviours:
  - {name: a, add: [g], action: {primitive: idle}, cost: 3}
)"),
            "m.yaml:6:52: unknown key 'cost' (expected one of: name, doc, preconditions, add, delete, activation, action)");
  EXPECT_EQ(module_error("format: officebot-network/1\nkind: module-set\n"),
            "m.yaml:2:7: expected 'kind: module', got 'kind: module-set'");
  EXPECT_EQ(module_error("format: officebot-network/2\nkind: module\n"),
            "m.yaml:1:9: format version 2 is not supported (this build reads version 1)");
}

TEST(LoaderErrors, VocabularyMistakes) {
  const auto error = [](const std::string& props) {
    try {
      (void)parse_vocabulary(props, test::kTinyPrimitives, "props.yaml", "prims.yaml");
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("format: officebot-network/1\nkind: propositions\npropositions:\n  - {name: a}\n  - {name: a}\n"),
            "props.yaml:5:12: duplicate proposition 'a' (first declared at line 4)");
  EXPECT_EQ(error("format: officebot-network/1\nkind: propositions\npropositions:\n  - {name: b, derived: {not: a}}\n"),
            "props.yaml:4:30: unknown proposition 'a' in 'derived' (declare it above 'b')");
}

/// The message a module-set text's load throws (files resolve in assets/networks).
std::string set_error(const std::string& text) {
  try {
    (void)parse_module_set(text, "s.yaml", test::networks_dir());
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

const char* kSetHead =
    "format: officebot-network/1\nkind: module-set\nname: s\npropositions: propositions.yaml\n"
    "primitives: primitives.yaml\n";  // lines 1-5

TEST(LoaderErrors, ModuleSetMistakes) {
  EXPECT_EQ(set_error(std::string(kSetHead) + R"(modules:
  - {module: navigate.yaml, role: common}
  - {module: navigate.yaml, role: common}
arbitration:
  - {module: navigate}
)"),
            "s.yaml:8:5: duplicate module name 'navigate' (first at line 7)");
  EXPECT_EQ(set_error(std::string(kSetHead) + R"(modules:
  - {module: navigate.yaml, role: common}
arbitration:
  - {module: avoid-obstacles}
)"),
            "s.yaml:9:14: arbitration names unknown module 'avoid-obstacles'");
  EXPECT_EQ(set_error(std::string(kSetHead) + R"(modules:
  - {module: navigate.yaml, role: helper}
arbitration:
  - {module: navigate}
)"),
            "s.yaml:7:35: unknown role 'helper' (expected task or common)");
  // go-to-room's find-door (line 18 of its file) delegates to navigate, absent here.
  const std::string missing = set_error(std::string(kSetHead) + R"(modules:
  - {module: go_to_room.yaml, role: task}
arbitration:
  - {module: task}
)");
  EXPECT_NE(missing.find("go_to_room.yaml:18:11: behaviour 'find-door' delegates to 'navigate', which is not in module set 's'"),
            std::string::npos)
      << missing;
}

}  // namespace
}  // namespace officebot::behaviour
