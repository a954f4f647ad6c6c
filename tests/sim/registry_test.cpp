// Tests engine/sim/src/registry.cpp, PrimitiveRegistry (primitives.cpp) and
// PropositionRegistry (engine/perception/src/registry.cpp): the engine's primitives and
// propositions registered by name, and a downstream project's driving an episode's parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "officebot/behaviour/loader.hpp"
#include "officebot/perception/registry.hpp"
#include "officebot/sim/registry.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

using behaviour::Parameter;

const std::string kProps =
    "format: officebot-network/1\nkind: propositions\npropositions:\n  - obstacle-front\n  - {name: ir-close, reading: 200}\n";
const std::string kPrims = "format: officebot-network/1\nkind: primitives\nprimitives:\n  - stop\n  - creep\n";

// The engine's registries and a downstream project's creep (left wheel at speed, right at half)
// and ir-close (a front sensor reads at least `reading`).
Registry extended() {
  Registry r = Registry::builtin();
  r.primitives.add({"creep", "", {Parameter::number("speed", "rad/s", 0, 3, 1, "")}},
                   [](const PrimitiveCall& c) -> MotorCommand { return {c.parameters[0], 0.5 * c.parameters[0], {}, {}}; });
  r.propositions.add({"ir-close", "ir", "", {Parameter::number("reading", "1", 0, 1023, 300, "")}},
                     [](const perception::PropositionCall& c) { return std::max(c.in.ir[2], c.in.ir[3]) >= c.parameters[0]; });
  return r;
}

TEST(Registry, TheEngineRegistersEveryDeclaredPrimitiveAndPropositionOnce) {
  const Registry r = Registry::builtin();
  EXPECT_EQ(r.primitives.names(), behaviour::Catalog::builtin().primitive_names());
  EXPECT_EQ(r.propositions.names(), behaviour::Catalog::builtin().proposition_names());
  EXPECT_EQ(r.catalog().primitive_names().size(), 10U);
  EXPECT_EQ(r.catalog().proposition_names().size(), 23U);
  // The built-ins go through the add() everyone calls: registering them again is a duplicate.
  PrimitiveRegistry again = PrimitiveRegistry::builtin();
  try {
    register_builtin_primitives(again);
    ADD_FAILURE() << "registered twice";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "motor primitive 'stop' is registered twice");
  }
  EXPECT_THROW(again.add({"spin", "", {}}, ControlLaw{}), std::invalid_argument);  // no law
}

TEST(Registry, ADownstreamLawDrivesTheActionsThatNameIt) {
  const Registry r = extended();
  const auto vocab = behaviour::parse_vocabulary(kProps, kPrims, "props.yaml", "prims.yaml", r.catalog());
  const robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  const MotorPrimitives motors(vocab->primitives, khepera, r.primitives);
  behaviour::Action creep;
  creep.primitive = *vocab->primitives.find("creep");
  creep.parameters = {2.0};
  robot::SensorReadings ir{}, light{};
  const perception::Percept percept;
  EXPECT_EQ(motors.execute(&creep, {ir, light, percept}), (MotorCommand{2.0, 1.0, {}, {}}));
  behaviour::Action stop;
  stop.primitive = *vocab->primitives.find("stop");
  EXPECT_EQ(motors.execute(&stop, {ir, light, percept}), MotorCommand{});
  // The engine's registry alone implements no creep.
  try {
    (void)MotorPrimitives(vocab->primitives, khepera);
    ADD_FAILURE() << "creep accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the simulator implements no motor primitive 'creep' (declared in prims.yaml; registered: "
                           "approach_bearing, arm_down, arm_up, follow_light, follow_wall, forward, grip, release, stop, "
                           "turn)");
  }
}

TEST(Registry, ADownstreamRuleSetsItsPropositionEveryStepWithTheVocabularysValue) {
  const Registry r = extended();
  const auto vocab = behaviour::parse_vocabulary(kProps, kPrims, "props.yaml", "prims.yaml", r.catalog());
  const robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  perception::Perceiver p(*vocab, khepera, {}, r.propositions);
  const auto close = vocab->propositions.id("ir-close"), front = vocab->propositions.id("obstacle-front");
  perception::SensorInput in;
  in.light.fill(5);
  // 200 (the vocabulary's reading, not the default 300) and up: close; obstacle-front at 450.
  for (const auto& [reading, want_close, want_front] :
       {std::tuple{150.0, false, false}, {200.0, true, false}, {250.0, true, false}, {500.0, true, true}, {0.0, false, false}}) {
    in.ir.fill(0);
    in.ir[3] = reading;
    const auto& table = p.update(in);
    EXPECT_EQ(table[close], want_close) << reading;
    EXPECT_EQ(table[front], want_front) << reading;
    EXPECT_EQ(p.facts()[perception::Fact::ObstacleFront], want_front) << reading;
  }
  try {
    (void)perception::Perceiver(*vocab, khepera, {});
    ADD_FAILURE() << "ir-close accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("perception computes no proposition 'ir-close' (declared in props.yaml; "
                                                  "registered: arm-down, at-goal-room,"))
        << e.what();
  }
}

}  // namespace
}  // namespace officebot::sim
