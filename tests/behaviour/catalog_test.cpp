// Tests engine/behaviour/src/catalog.cpp and the loader's lookups in it: registered declarations
// by name (issue 16, item 3), the engine's own, and the messages for names nobody registered.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "officebot/behaviour/catalog.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/core/error.hpp"

namespace officebot::behaviour {
namespace {

std::string load_error(const std::string& propositions, const std::string& primitives, const Catalog& catalog) {
  try {
    (void)parse_vocabulary(propositions, primitives, "props.yaml", "prims.yaml", catalog);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

const std::string kProps = "format: officebot-network/1\nkind: propositions\npropositions:\n";
const std::string kPrims = "format: officebot-network/1\nkind: primitives\nprimitives:\n";

// A catalog with one primitive and one proposition of a downstream project's.
Catalog own_catalog() {
  Catalog c;
  c.add(Primitive{"creep", "slowly ahead", {Parameter::number("speed", "rad/s", 0, 3, 1, "wheel speed")}});
  c.add(PropositionDeclaration{"ir-close", "ir", "a front sensor reads at least `reading`",
                               {Parameter::integer("reading", "1", 0, 1023, 300, "10-bit reading")}});
  return c;
}

TEST(Catalog, TheEngineDeclaresItsTenPrimitivesAndTwentyThreePropositionsInNameOrder) {
  const Catalog& c = Catalog::builtin();
  EXPECT_EQ(join_names(c.primitive_names()),
            "approach_bearing, arm_down, arm_up, follow_light, follow_wall, forward, grip, release, stop, turn");
  EXPECT_EQ(c.proposition_names().size(), 23U);
  EXPECT_EQ(c.proposition_names().front(), "arm-down");
  EXPECT_EQ(c.proposition_names().back(), "wall-right");
  const Primitive* fw = c.primitive("follow_wall");
  ASSERT_NE(fw, nullptr);
  ASSERT_EQ(fw->parameters.size(), 5U);
  EXPECT_EQ(fw->parameters[0].describe(), "side: one of left, right, search, default right");
  EXPECT_EQ(fw->parameters[1].describe(), "distance: number in [0.005, 0.1] m, default 0.03");
  EXPECT_EQ(c.proposition("door-seen")->source, "camera");
  EXPECT_EQ(c.primitive("creep"), nullptr);
}

TEST(Catalog, TheOrderOfRegistrationDoesNotChangeTheCatalog) {
  Catalog a, b;
  for (const char* n : {"zeta", "alpha", "mid"}) a.add(Primitive{n, "", {}});
  for (const char* n : {"mid", "zeta", "alpha"}) b.add(Primitive{n, "", {}});
  EXPECT_EQ(a.primitive_names(), b.primitive_names());
  EXPECT_EQ(join_names(a.primitive_names()), "alpha, mid, zeta");
}

TEST(Catalog, MalformedAndDuplicateDeclarationsAreRefusedByName) {
  Catalog c = own_catalog();
  const auto message = [&](auto declaration) -> std::string {
    try {
      c.add(declaration);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(Primitive{"creep", "", {}}), "motor primitive 'creep' is registered twice");
  EXPECT_EQ(message(Primitive{"bad name", "", {}}), "'bad name' is not a valid primitive name");
  EXPECT_EQ(message(Primitive{"p", "", {Parameter::number("x", "", 2, 1, std::nullopt, "")}}),
            "parameter 'x' of 'p': min 2 exceeds max 1");
  EXPECT_EQ(message(Primitive{"q", "", {Parameter::number("x", "", 0, 1, 5, "")}}),
            "parameter 'x' of 'q': default 5 is outside [0, 1]");
  EXPECT_EQ(message(Primitive{"r", "", {Parameter::number("x", "", 0, 1, 0, ""), Parameter::number("x", "", 0, 1, 0, "")}}),
            "duplicate parameter 'x' of 'r'");
  EXPECT_EQ(message(PropositionDeclaration{"ir-close", "ir", "", {}}), "observed proposition 'ir-close' is registered twice");
  EXPECT_THROW((void)Parameter::label("side", {"left", "right"}, "middle", ""), std::invalid_argument);
}

TEST(CatalogLoader, ANameNobodyRegisteredIsRefusedAtItsLineWithTheRegisteredNames) {
  const Catalog c = own_catalog();
  EXPECT_EQ(load_error(kProps + "  - ir-close\n", kPrims + "  - creep\n  - crepe\n", c),
            "prims.yaml:5:5: unknown motor primitive 'crepe': none of that name is registered (registered: creep; a "
            "primitive no engine implements is declared with its parameters: {name: crepe, doc: ..., parameters: [...]})");
  EXPECT_EQ(load_error(kProps + "  - ir-closer\n", kPrims + "  - creep\n", c),
            "props.yaml:4:5: unknown proposition 'ir-closer': no observed proposition of that name is registered "
            "(registered: ir-close; a proposition no engine computes is declared with a doc: {name: ir-closer, doc: ...})");
  // A map of a name and values that no registered proposition takes: refused the same way.
  EXPECT_EQ(load_error(kProps + "  - {name: ir-closer, reading: 3}\n", kPrims + "  - creep\n", c).substr(0, 60),
            "props.yaml:4:12: unknown proposition 'ir-closer': no observe");
}

TEST(CatalogLoader, ARegisteredNameIsNotDeclaredAgain) {
  const Catalog c = own_catalog();
  EXPECT_EQ(load_error(kProps + "  - ir-close\n", kPrims + "  - {name: creep, doc: again}\n", c),
            "prims.yaml:4:12: 'creep' is a registered motor primitive: its parameters and doc come from its "
            "registration; list it by name (- creep)");
  EXPECT_EQ(load_error(kProps + "  - {name: ir-close, source: camera}\n", kPrims + "  - creep\n", c),
            "props.yaml:4:12: 'ir-close' is a registered observed proposition: its source and doc come from its "
            "registration; list it by name (- ir-close)");
}

TEST(CatalogLoader, ARegisteredPropositionTakesItsDeclaredParametersFromTheVocabulary) {
  const Catalog c = own_catalog();
  const auto v = parse_vocabulary(kProps + "  - ir-close\n  - {name: other, doc: declared here}\n", kPrims + "  - creep\n",
                                  "props.yaml", "prims.yaml", c);
  const PropositionId id = v->propositions.id("ir-close");
  ASSERT_EQ(v->propositions.parameters(id).size(), 1U);
  EXPECT_DOUBLE_EQ(v->propositions.parameters(id)[0], 300.0);  // the declared default
  EXPECT_EQ(v->propositions[id].source, "ir");
  EXPECT_EQ(v->propositions[id].doc, "a front sensor reads at least `reading`");
  EXPECT_TRUE(v->propositions.parameters(v->propositions.id("other")).empty());
  EXPECT_EQ(v->primitives[0].parameters[0].name, "speed");

  const auto w = parse_vocabulary(kProps + "  - {name: ir-close, reading: 120}\n", kPrims + "  - creep\n", "props.yaml",
                                  "prims.yaml", c);
  EXPECT_DOUBLE_EQ(w->propositions.parameters(0)[0], 120.0);
  EXPECT_EQ(load_error(kProps + "  - {name: ir-close, reading: 1200}\n", kPrims + "  - creep\n", c),
            "props.yaml:4:31: 'reading' = 1200 is out of range: expected a number in [0, 1023]");
  EXPECT_EQ(load_error(kProps + "  - {name: ir-close, reading: 12.5}\n", kPrims + "  - creep\n", c),
            "props.yaml:4:31: 'reading' of proposition 'ir-close' must be a whole number");
  EXPECT_EQ(load_error(kProps + "  - {name: ir-close, level: 3}\n", kPrims + "  - creep\n", c),
            "props.yaml:4:22: unknown parameter 'level' of proposition 'ir-close' (its parameters: reading)");
}

// A module of a set naming a primitive or proposition its vocabulary lacks: the message says
// whether it is registered (then it only needs listing) and otherwise what is.
TEST(CatalogLoader, AModuleOfASetNamingWhatItsVocabularyLacksIsToldWhatIsRegistered) {
  Catalog c = own_catalog();
  c.add(Primitive{"stop", "", {}});
  const auto set = [&](const std::string& action, const std::string& precondition) -> std::string {
    try {
      (void)parse_module_set("format: officebot-network/1\nkind: module-set\nname: s\n"
                             "propositions: [ir-close, {name: g, doc: goal}]\nprimitives: [stop]\n"
                             "modules:\n  - role: common\n    module:\n      name: m\n      goal: [g]\n"
                             "      behaviours:\n        - name: b\n          preconditions: [" + precondition + "]\n"
                             "          add: [g]\n          action: {primitive: " + action + "}\n"
                             "arbitration:\n  - {module: m}\n",
                             "s.yaml", {}, {}, c);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(set("creep", "ir-close"),
            "s.yaml:15:31: unknown primitive 'creep' in the action of 'b' (s.yaml declares: stop; it is registered: "
            "list it there)");
  EXPECT_EQ(set("crawl", "ir-close"),
            "s.yaml:15:31: unknown primitive 'crawl' in the action of 'b' (s.yaml declares: stop; registered: creep, stop)");
  EXPECT_EQ(set("stop", "ir-far"),
            "s.yaml:13:27: unknown proposition 'ir-far' in 'preconditions' of 'b' (not declared in s.yaml; registered: "
            "ir-close)");
  EXPECT_EQ(set("stop", "ir-close"), "");
}

}  // namespace
}  // namespace officebot::behaviour
