// Tests of engine/behaviour/src/vocabulary.cpp: derived propositions and lookups.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "officebot/behaviour/vocabulary.hpp"

namespace officebot::behaviour {
namespace {

TEST(Propositions, DerivedOnesFollowTheirRule) {
  Propositions v;
  const auto a = v.add({"a", "", "", Derivation::None, {}});
  const auto b = v.add({"b", "", "", Derivation::None, {}});
  const auto n = v.add({"not-a", "", "", Derivation::Not, {a}});
  const auto all = v.add({"all", "", "", Derivation::AllOf, {a, b}});
  const auto any = v.add({"any", "", "", Derivation::AnyOf, {a, b}});
  const auto none = v.add({"none", "", "", Derivation::NoneOf, {a, b}});
  const auto chained = v.add({"chained", "", "", Derivation::Not, {none}});  // uses a derived one
  struct Row { bool a, b, n, all, any, none; };
  for (const Row row : {Row{false, false, true, false, false, true}, Row{true, false, false, false, true, false},
                        Row{true, true, false, true, true, false}}) {
    PropositionTable t(v.size());
    t.set(a, row.a);
    t.set(b, row.b);
    v.derive(t);
    EXPECT_EQ(t[n], row.n);
    EXPECT_EQ(t[all], row.all);
    EXPECT_EQ(t[any], row.any);
    EXPECT_EQ(t[none], row.none);
    EXPECT_EQ(t[chained], !row.none);
  }
}

TEST(Propositions, ShippedDerivationsReadTheSensorsRight) {
  const auto vocab = test::shipped_vocabulary();
  const Propositions& p = vocab->propositions;
  const auto clear = p.table({"in-corridor"});
  EXPECT_TRUE(clear[p.id("path-clear")]);
  EXPECT_TRUE(clear[p.id("hand-empty")]);
  EXPECT_FALSE(clear[p.id("in-other-room")]);
  const auto blocked = p.table({"obstacle-right", "object-held"});
  EXPECT_FALSE(blocked[p.id("path-clear")]);
  EXPECT_FALSE(blocked[p.id("hand-empty")]);
  EXPECT_TRUE(blocked[p.id("in-other-room")]);
}

TEST(Propositions, RejectDuplicatesAndForwardOperands) {
  Propositions v;
  v.add({"a", "", "", Derivation::None, {}});
  EXPECT_THROW(v.add({"a", "", "", Derivation::None, {}}), std::invalid_argument);
  EXPECT_THROW(v.add({"b", "", "", Derivation::Not, {5}}), std::invalid_argument);
  EXPECT_THROW(v.add({"c", "", "", Derivation::Not, {0, 0}}), std::invalid_argument);
  EXPECT_THROW((void)v.id("zzz"), std::out_of_range);
  EXPECT_EQ(v.id("a"), 0u);
}

TEST(Primitives, ParametersInDeclarationOrderWithDefaultsAndLabels) {
  const auto vocab = test::shipped_vocabulary();
  const auto index = vocab->primitives.find("follow_wall");
  ASSERT_TRUE(index);
  const Primitive& fw = vocab->primitives[*index];
  ASSERT_EQ(fw.parameters.size(), 5u);
  EXPECT_EQ(fw.parameter("lost"), 4u);
  EXPECT_DOUBLE_EQ(*fw.parameters[4].fallback, 1000.0);
  EXPECT_EQ(fw.parameter("side"), 0u);
  EXPECT_EQ(fw.parameters[0].labels, (std::vector<std::string>{"left", "right", "search"}));
  EXPECT_DOUBLE_EQ(*fw.parameters[0].fallback, 1.0);  // "right"
  EXPECT_EQ(fw.parameters[1].unit, "m");
  EXPECT_DOUBLE_EQ(*fw.parameters[1].fallback, 0.03);
  EXPECT_FALSE(fw.parameter("speeed"));
}

}  // namespace
}  // namespace officebot::behaviour
