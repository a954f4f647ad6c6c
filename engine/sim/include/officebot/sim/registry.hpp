#pragma once
/// \file The registries an episode is assembled with: motor primitives (primitives.hpp) and observed
/// propositions (perception/registry.hpp), and the catalog of their declarations the loaders read.
///
///   sim::Registry registry = sim::Registry::builtin();      // the engine's, copied
///   registry.primitives.add(declaration, law);              // a downstream project's own
///   registry.propositions.add(declaration, rule);
///   auto modules = behaviour::load_module_set(file, {}, registry.catalog());
///   perception::Perceiver perceiver(modules.vocabulary(), robot, config, registry.propositions);
///   sim::MotorPrimitives motors(modules.vocabulary().primitives, robot, registry.primitives);
///
/// docs/extending.md walks through it; tests/downstream/extend.cpp runs it.
#include "officebot/behaviour/catalog.hpp"
#include "officebot/perception/registry.hpp"
#include "officebot/sim/primitives.hpp"

namespace officebot::sim {

struct Registry {
  PrimitiveRegistry primitives;
  perception::PropositionRegistry propositions;

  /// A copy of the engine's registries (PrimitiveRegistry::builtin(), PropositionRegistry::builtin()).
  [[nodiscard]] static Registry builtin();
  /// The declarations of both, by name, for the loaders (behaviour::load_module_set).
  [[nodiscard]] behaviour::Catalog catalog() const;
};

}  // namespace officebot::sim
