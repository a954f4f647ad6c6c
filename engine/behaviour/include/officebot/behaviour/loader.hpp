#pragma once
/// \file Loading module files (`format: officebot-network/1`, docs/networks.md) from a file or
/// from a string. Every problem throws officebot::LoadError naming file, line and column.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "officebot/behaviour/catalog.hpp"
#include "officebot/behaviour/module_set.hpp"
#include "officebot/behaviour/network.hpp"
#include "officebot/behaviour/vocabulary.hpp"

namespace officebot::behaviour {

/// The format string every network file declares (with `kind:` saying which file it is).
inline constexpr const char* kNetworkFormat = "officebot-network";
inline constexpr int kNetworkFormatVersion = 1;

/// A propositions file (`kind: propositions`) and a primitives file (`kind: primitives`). Names
/// listed alone are looked up in `catalog` (the registered declarations; an unknown one throws
/// LoadError naming it and the registered names); maps declare what the catalog lacks.
[[nodiscard]] std::shared_ptr<const Vocabulary> load_vocabulary(const std::filesystem::path& propositions,
                                                                const std::filesystem::path& primitives,
                                                                const Catalog& catalog = Catalog::builtin());
/// The same from text; the names stand for the files in messages.
[[nodiscard]] std::shared_ptr<const Vocabulary> parse_vocabulary(const std::string& propositions_text,
                                                                 const std::string& primitives_text,
                                                                 const std::string& propositions_name = "propositions",
                                                                 const std::string& primitives_name = "primitives",
                                                                 const Catalog& catalog = Catalog::builtin());

/// What an experiment changes in every module it loads (the ablation and sensitivity studies):
/// the activation form, the paper's weights of Eq. (1)-(2) and the selection threshold θ of the
/// variant in force. Unset fields keep what the files say. Values out of the files' ranges throw
/// std::invalid_argument.
struct NetworkOverrides {
  std::optional<Variant> variant;
  std::optional<double> environment, goal, predecessor, successor, conflictor;  ///< PaperParams
  std::optional<double> threshold;                                             ///< SelectionParams
  NetworkOverrides() = default;
  NetworkOverrides(std::nullopt_t) {}                            // NOLINT: a variant or nothing reads as
  NetworkOverrides(std::optional<Variant> v) : variant(v) {}     // NOLINT: an override of the form alone
  NetworkOverrides(Variant v) : variant(v) {}                    // NOLINT
  [[nodiscard]] bool empty() const {
    return !variant && !environment && !goal && !predecessor && !successor && !conflictor && !threshold;
  }
  /// Applies the overrides to one module's parameters (after the file's).
  void apply(NetworkParams& params) const;

  /// The overridable numbers: the name experiments give them (`network: {goal: 1.5}`), the
  /// module files' block it belongs to, the field, its range (the module files' range,
  /// docs/networks.md) and where it goes.
  struct Key {
    const char* name;
    const char* block;  ///< "paper" or "selection"
    std::optional<double> NetworkOverrides::*field;
    double lo, hi;
    double& (*target)(NetworkParams&);
  };
  [[nodiscard]] static const std::array<Key, 6>& keys();
};

/// A module file (`kind: module`) over a vocabulary. The role is Task unless a module set says
/// otherwise. `overrides` change what the file says (NetworkOverrides).
[[nodiscard]] Module load_module(const std::filesystem::path& file, std::shared_ptr<const Vocabulary> vocabulary,
                                 const NetworkOverrides& overrides = {});
/// From text; `name` stands for the file in messages, `folder` resolves `merge:` paths.
[[nodiscard]] Module parse_module(const std::string& text, const std::string& name,
                                  std::shared_ptr<const Vocabulary> vocabulary,
                                  const std::filesystem::path& folder = {},
                                  const NetworkOverrides& overrides = {});

/// A module-set file (`kind: module-set`): its vocabulary, modules and arbitration rules.
/// `overrides` apply to the set's and every module's parameters (for experiments); its
/// vocabulary's names are looked up in `catalog` (load_vocabulary).
[[nodiscard]] ModuleSet load_module_set(const std::filesystem::path& file, const NetworkOverrides& overrides = {},
                                        const Catalog& catalog = Catalog::builtin());
/// From text; relative paths inside resolve against `folder`.
[[nodiscard]] ModuleSet parse_module_set(const std::string& text, const std::string& name,
                                         const std::filesystem::path& folder = {},
                                         const NetworkOverrides& overrides = {},
                                         const Catalog& catalog = Catalog::builtin());

}  // namespace officebot::behaviour
