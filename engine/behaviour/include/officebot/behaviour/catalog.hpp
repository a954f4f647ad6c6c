#pragma once
/// \file The declarations of the registered motor primitives and observed propositions, by name:
/// what the vocabulary loaders (loader.hpp) look names up in, as BehaviorTree.CPP's factory keeps
/// each node type's manifest (its ports) beside its builder.
///
/// A declaration says what a thing is called, what it means and which parameters it takes
/// (name, type, range, default, doc); the code that implements it is registered with it, in the
/// library that has its inputs: motor primitives with their control laws in engine/sim
/// (sim::PrimitiveRegistry), observed propositions with their rules in engine/perception
/// (perception::PropositionRegistry); sim::Registry holds both and gives their Catalog.
/// docs/extending.md has a worked example.
///
/// The engine's own primitives and propositions are declared here as data (Catalog::builtin()),
/// so that this pure library loads the shipped vocabulary files by itself; sim and perception
/// register their laws under these declarations through the same add() a downstream project calls.
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/behaviour/vocabulary.hpp"

namespace officebot::behaviour {

/// An observed proposition as registered: who computes it, what makes it true, its parameters.
struct PropositionDeclaration {
  std::string name;                 ///< e.g. "door-seen"
  std::string source;               ///< camera, ir, light, gripper, odometry, planner
  std::string doc;
  std::vector<Parameter> parameters;  ///< a vocabulary file may set them (docs/networks.md)
};

/// Throws std::invalid_argument naming the declaration when it is malformed: a name that is no
/// word (letters, digits, '-', '_', '.'), a duplicate parameter, min > max, a default outside
/// the range (or not a whole number for an integer), a label parameter without labels.
void validate(const Primitive& declaration);
void validate(const PropositionDeclaration& declaration);

/// Declarations by name. Iteration and listings are in name order, whatever the order of
/// registration: a catalog built in two orders is the same catalog.
class Catalog {
 public:
  /// Adds a declaration; throws std::invalid_argument on a duplicate name or a malformed one.
  void add(Primitive declaration);
  void add(PropositionDeclaration declaration);

  [[nodiscard]] const Primitive* primitive(std::string_view name) const;
  [[nodiscard]] const PropositionDeclaration* proposition(std::string_view name) const;
  /// Sorted names, for messages ("registered: arm_down, arm_up, ...").
  [[nodiscard]] std::vector<std::string> primitive_names() const;
  [[nodiscard]] std::vector<std::string> proposition_names() const;

  /// The engine's own declarations: builtin_primitives() and builtin_propositions().
  [[nodiscard]] static const Catalog& builtin();

 private:
  std::map<std::string, Primitive, std::less<>> primitives_;
  std::map<std::string, PropositionDeclaration, std::less<>> propositions_;
};

/// The engine's motor primitives (engine/sim implements them; docs/networks.md gives each law),
/// in the order of assets/networks/primitives.yaml.
[[nodiscard]] const std::vector<Primitive>& builtin_primitives();
/// The engine's observed propositions (engine/perception computes them), in the order of
/// assets/networks/propositions.yaml.
[[nodiscard]] const std::vector<PropositionDeclaration>& builtin_propositions();

/// "a, b, c" ("none" when empty).
[[nodiscard]] std::string join_names(const std::vector<std::string>& names);

/// How messages name a declaration's kind: "motor primitive", "observed proposition".
[[nodiscard]] inline const char* kind_of(const Primitive&) { return "motor primitive"; }
[[nodiscard]] inline const char* kind_of(const PropositionDeclaration&) { return "observed proposition"; }

/// Declarations by name, each with what implements it (a control law, a rule): the shape of
/// sim::PrimitiveRegistry and perception::PropositionRegistry. Iteration is in name order.
template <class Declaration, class Implementation>
class Registry {
 public:
  struct Entry {
    Declaration declaration;
    Implementation implementation;
  };

  /// Registers `declaration`, implemented by `implementation`. Throws std::invalid_argument on a
  /// duplicate name, a malformed declaration (validate) or an empty implementation.
  void add(Declaration declaration, Implementation implementation) {
    validate(declaration);
    const std::string what = std::string(kind_of(declaration)) + " '" + declaration.name + "'";
    if (!implementation) throw std::invalid_argument(what + " is registered without an implementation");
    if (entries_.contains(declaration.name)) throw std::invalid_argument(what + " is registered twice");
    std::string name = declaration.name;
    entries_.emplace(std::move(name), Entry{std::move(declaration), std::move(implementation)});
  }
  [[nodiscard]] const Entry* find(std::string_view name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  /// Sorted.
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : entries_) out.push_back(kv.first);
    return out;
  }
  /// Adds every declaration to `catalog` (for the loaders).
  void declare(Catalog& catalog) const {
    for (const auto& kv : entries_) catalog.add(kv.second.declaration);
  }

 private:
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace officebot::behaviour
