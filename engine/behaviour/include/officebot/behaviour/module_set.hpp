#pragma once
/// \file Modules (one behaviour network each, paper Fig. 2) and the module set that arbitrates
/// between them every step by rules declared in data.
///
/// Each step steps the common modules and the active task module, then walks the arbitration
/// rules in order; the first rule that fires names the winning module and behaviour. The
/// decision says which rule fired and why, for the trace.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "officebot/behaviour/network.hpp"
#include "officebot/behaviour/vocabulary.hpp"
#include "officebot/core/error.hpp"

namespace officebot::behaviour {

enum class ModuleRole : std::uint8_t {
  Task,    ///< activated by the planner for one sub-goal (go to a room, find objects)
  Common,  ///< serves every task module (navigate, avoid obstacles); stepped every step
};

/// A parameter a module binds when the planner activates it (e.g. the target room). The
/// networks do not read it: perception computes the propositions relative to it.
struct ModuleParameter {
  std::string name;                 ///< e.g. "room"
  std::string doc;
  long min = 0, max = 0;            ///< integer range, inclusive (when `labels` and `domain` are empty)
  std::vector<std::string> labels;  ///< or: the allowed words (e.g. fetch, deliver)
  /// Or: a domain the episode fills from what it loaded (kParameterDomains: "rooms", the office's
  /// room ids), so a module fits any office; see ModuleSet::set_domain.
  std::string domain;
  friend bool operator==(const ModuleParameter&, const ModuleParameter&) = default;
};

/// The domains a module parameter may declare (`domain: NAME` in a module file) and what each is.
struct ParameterDomainInfo {
  const char* name;
  const char* what;  ///< how messages name its values
};
inline constexpr ParameterDomainInfo kParameterDomains[] = {
    {"rooms", "the office's rooms"},
};

/// A parameter's bound value, as text ("2", "deliver").
struct Binding {
  std::string name;
  std::string value;
  friend bool operator==(const Binding&, const Binding&) = default;
};

struct Module {
  Network network;                  ///< its name is the module's name
  ModuleRole role = ModuleRole::Task;
  std::string doc;
  std::string file;                 ///< where it was loaded from ("" when built in code)
  std::vector<ModuleParameter> parameters;
  std::vector<SourceMark> behaviour_marks;  ///< where each behaviour was declared (for messages)
  /// What ends the sub-goal the module is activated for (a task module): all of these hold. The
  /// module file's `done_when`, by default its goal. A monolithic network pursues a wider goal
  /// (the sub-goal's proposition and path-clear, moving) but is done with the sub-goal alone.
  PropositionList done_when;
  [[nodiscard]] const std::string& name() const { return network.name(); }
  /// done_when, or the goal when it is empty (modules built in code).
  [[nodiscard]] const PropositionList& sub_goal() const { return done_when.empty() ? network.goal() : done_when; }
};

/// When an arbitration rule fires for its module.
enum class RuleCondition : std::uint8_t {
  Selects,         ///< the module selected a behaviour (after any lowering) that does not delegate
  AboveThreshold,  ///< ... and it was above the nominal threshold (no lowering this step)
  Delegated,       ///< the active task module's selection delegates to this module, and it selected
  TaskIdle,        ///< no task module is active or it selected nothing, and this module selected
};

struct ArbitrationRule {
  static constexpr std::size_t kActiveTask = static_cast<std::size_t>(-1);
  std::size_t module = kActiveTask;  ///< index into the set's modules, or the active task module
  RuleCondition when = RuleCondition::Selects;
  std::string why;                   ///< the reason the trace shows when it fires
};

/// The result of one ModuleSet step; valid until the next step.
struct Decision {
  std::optional<std::size_t> module;       ///< the winning module
  std::optional<BehaviourId> behaviour;    ///< its selected behaviour
  const Action* action = nullptr;          ///< what to drive (null when no rule fired: stop)
  std::optional<std::size_t> rule;         ///< index of the rule that fired
  std::string_view why;                    ///< that rule's reason ("" when none fired)
  std::optional<std::size_t> task;         ///< the active task module
  std::optional<BehaviourId> task_behaviour;  ///< what the task module selected (even if it lost or delegated)
  /// Behaviours + links of the networks stepped (the selection's work, a machine-free cost).
  std::size_t work = 0;
};

/// The modules of one configuration and their arbitration. Copies share the const modules and
/// own their states, so one loaded set can be copied per trial.
class ModuleSet {
 public:
  /// Throws std::invalid_argument when the parts do not fit together (unknown rule module,
  /// delegation to a missing or non-common module, a common module that delegates).
  ModuleSet(std::shared_ptr<const Vocabulary> vocabulary, std::string name, std::vector<Module> modules,
            std::vector<ArbitrationRule> rules);

  [[nodiscard]] const std::string& name() const { return *name_; }
  [[nodiscard]] const Vocabulary& vocabulary() const { return *vocabulary_; }
  [[nodiscard]] const std::shared_ptr<const Vocabulary>& vocabulary_ptr() const { return vocabulary_; }
  [[nodiscard]] std::span<const Module> modules() const { return *modules_; }
  [[nodiscard]] const Module& module(std::size_t index) const { return (*modules_)[index]; }
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  [[nodiscard]] std::span<const ArbitrationRule> rules() const { return *rules_; }

  /// Fills a domain (kParameterDomains) with its values as bindings write them: the episode, once
  /// it has loaded the office, sets "rooms" to the office's room ids ("1", ..., "5"). A parameter
  /// of an unfilled domain refuses every value. Throws std::invalid_argument for an unknown domain.
  void set_domain(std::string_view domain, std::vector<std::string> values);
  /// The values of a domain (empty when it was not filled).
  [[nodiscard]] std::span<const std::string> domain(std::string_view domain) const;

  /// Why activate(module, bindings) would refuse, or nullopt when it would accept: the module is
  /// unknown or common, a parameter is missing, unknown, bound twice, out of its range or labels,
  /// or not one of its domain's values (the message lists them, e.g. "one of the office's rooms
  /// (1, 2, 3, 4, 5), got '9'").
  [[nodiscard]] std::optional<std::string> refusal(std::string_view module, const std::vector<Binding>& bindings) const;

  /// Makes `module` (a task module) the active one with its parameters bound, and resets its
  /// state. Every parameter must be bound once, within its range, labels or domain; throws
  /// std::invalid_argument with refusal()'s message otherwise (the planner's mistake, caught at the call).
  void activate(std::string_view module, std::vector<Binding> bindings = {});
  /// No task module is active (only the common modules run).
  void deactivate();
  [[nodiscard]] std::optional<std::size_t> active_task() const { return active_; }
  [[nodiscard]] std::span<const Binding> bindings() const { return bindings_; }

  /// One arbitration step over `observed` (the vocabulary's size; derived propositions are
  /// recomputed here). Allocates nothing.
  const Decision& step(const PropositionTable& observed);
  [[nodiscard]] const Decision& decision() const { return decision_; }
  /// The last step's report of a module (stale for a task module that is not active).
  [[nodiscard]] const StepReport& report(std::size_t module) const { return states_[module].report; }
  [[nodiscard]] const NetworkState& state(std::size_t module) const { return states_[module]; }
  /// The last step's propositions, derived ones included.
  [[nodiscard]] const PropositionTable& propositions() const { return truth_; }
  /// Every module back to its initial activations; no task active.
  void reset();

 private:
  [[nodiscard]] bool delegates(std::size_t module, BehaviourId behaviour) const;

  std::shared_ptr<const Vocabulary> vocabulary_;
  std::shared_ptr<const std::string> name_;
  std::shared_ptr<const std::vector<Module>> modules_;
  std::shared_ptr<const std::vector<ArbitrationRule>> rules_;
  /// Per module, per behaviour: the module index it delegates to, or -1.
  std::shared_ptr<const std::vector<std::vector<std::int32_t>>> delegate_to_;

  /// Filled domains: name and values (a few entries; copied with the set, it is per episode).
  std::vector<std::pair<std::string, std::vector<std::string>>> domains_;
  std::vector<NetworkState> states_;
  std::optional<std::size_t> active_;
  std::vector<Binding> bindings_;
  PropositionTable truth_;
  Decision decision_;
};

[[nodiscard]] const char* to_string(ModuleRole role);
[[nodiscard]] const char* to_string(RuleCondition condition);

}  // namespace officebot::behaviour
