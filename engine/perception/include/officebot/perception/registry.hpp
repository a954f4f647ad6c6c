#pragma once
/// \file Observed propositions registered by name (BehaviorTree.CPP's registerNodeType): each
/// entry is a declaration (name, source, doc, parameters: behaviour/catalog.hpp) and the rule
/// that computes its truth value every step from what the Perceiver sensed and found. The
/// Perceiver (propositions.hpp) evaluates the rule of every observed proposition of its vocabulary.
///
/// The engine's own propositions are registered by register_builtin_propositions, through the
/// same add() a downstream project calls; their rules read the Perceiver's Facts. A downstream
/// rule may read the sensor input, the percept and the facts. docs/extending.md has an example.
#include <functional>
#include <span>

#include "officebot/behaviour/catalog.hpp"
#include "officebot/perception/propositions.hpp"

namespace officebot::perception {

/// What a proposition's rule reads, once per step, after the Perceiver's own update.
struct PropositionCall {
  const SensorInput& in;               ///< this step's sensor data (no true pose)
  const Percept& percept;              ///< the bearings and beliefs the Perceiver made of it
  const Facts& facts;                  ///< the Perceiver's findings (the built-in propositions' values)
  const Target& target;                ///< what the active task module was bound with
  std::span<const double> parameters;  ///< the declared parameters' values, in declaration order
};

/// Computes a proposition's truth value. Must be a pure function of the call (no hidden state),
/// so that an episode stays deterministic for its seed.
using PropositionRule = std::function<bool(const PropositionCall&)>;

/// Observed propositions by name: add(declaration, rule). Copyable: a downstream project copies
/// builtin() and adds its own.
class PropositionRegistry : public behaviour::Registry<behaviour::PropositionDeclaration, PropositionRule> {
 public:
  /// The engine's propositions (register_builtin_propositions into an empty registry, once).
  [[nodiscard]] static const PropositionRegistry& builtin();
};

/// Registers the engine's observed propositions (behaviour::builtin_propositions(), each reading
/// one of the Perceiver's Facts). Throws std::logic_error when a declaration and the facts disagree.
void register_builtin_propositions(PropositionRegistry& registry);

}  // namespace officebot::perception
