#pragma once
/// \file One behaviour network (one module's): behaviours with their lists, the derived links,
/// the goal, the parameters, and the step — Eq. (1)-(2) of Yoon & Cho (2012) or Maes (1989) —
/// followed by selection with a lowering threshold.
///
/// The Network is the const model (what was loaded, links derived once); a NetworkState is the
/// mutable data (activations, threshold, the last step's report and scratch buffers). A step
/// allocates nothing once the state exists. docs/model.md gives every formula as implemented.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/behaviour/vocabulary.hpp"

namespace officebot::behaviour {

/// Index of a behaviour in its network (declaration order).
using BehaviourId = std::uint32_t;

/// A condition that must be true for a behaviour to be executable.
using Precondition = PropositionId;
using Preconditions = std::vector<Precondition>;
/// Conditions likely to become true when the behaviour runs.
using AddList = PropositionList;
/// Conditions likely to become false when the behaviour runs.
using DeleteList = PropositionList;
/// A module's goal: propositions it wants true (each one is a goal m of Eq. (1)).
using Goal = PropositionList;

/// What a behaviour drives when selected: a motor primitive with its parameters, or a hand-over
/// to a common module ("navigate serves the task module").
struct Action {
  static constexpr std::size_t kNoPrimitive = static_cast<std::size_t>(-1);
  std::size_t primitive = kNoPrimitive;  ///< index into Primitives; kNoPrimitive when delegating
  std::vector<double> parameters;        ///< one per Primitive::parameters, in that order (labels as their index)
  std::string delegate;                  ///< name of the common module that acts instead (empty: none)
  [[nodiscard]] bool delegates() const { return !delegate.empty(); }
};

struct Behaviour {
  std::string name;                      ///< unique in its network
  std::string doc;
  Preconditions preconditions;
  AddList add_list;
  DeleteList delete_list;
  double activation = 0;                 ///< activation before the first step (carried into it)
  Action action;
};

/// i → j when add_i ∩ pre_j ≠ ∅: i would enable j (j is a successor of i).
struct SuccessorLink {
  BehaviourId from = 0, to = 0;
  PropositionList via;                   ///< add_from ∩ pre_to
  friend bool operator==(const SuccessorLink&, const SuccessorLink&) = default;
};
/// i → j when pre_i ∩ add_j ≠ ∅: j would enable i (the reverse of the successor link j → i).
struct PredecessorLink {
  BehaviourId from = 0, to = 0;
  PropositionList via;                   ///< pre_from ∩ add_to
  friend bool operator==(const PredecessorLink&, const PredecessorLink&) = default;
};
/// i → j when pre_i ∩ del_j ≠ ∅: j would destroy a precondition of i (j is a conflictor of i).
struct ConflictorLink {
  BehaviourId from = 0, to = 0;
  PropositionList via;                   ///< pre_from ∩ del_to
  friend bool operator==(const ConflictorLink&, const ConflictorLink&) = default;
};

enum class Variant : std::uint8_t {
  Paper,  ///< Yoon & Cho (2012) Eq. (1)-(2), as rebuilt in DESIGN.md §1.1
  Maes,   ///< Maes (1989), "How to do the right thing"
};

/// Eq. (1)-(2) weights and exchange schedule. Typical values are the defaults.
struct PaperParams {
  double environment = 1.0;    ///< w_e: energy per true precondition, Eq. (1); [0, 100]
  double goal = 1.5;           ///< w_g: energy per unsatisfied goal in the add list, Eq. (1); [0, 100]
  double predecessor = 0.5;    ///< w_p: fraction of A_j taken back from a behaviour i would enable; [0, 1]
  double successor = 0.5;      ///< w_s: fraction of A_j taken from an executable behaviour that enables i; [0, 1]
  double conflictor = 0.5;     ///< w_c: fraction of A_j lost to a behaviour whose preconditions i would destroy; [0, 1]
  int rounds = 2;              ///< exchange rounds of Eq. (2) per step; [1, 100]
  double carry_over = 0.0;     ///< fraction of the last step's activation kept (0: none); [0, 1]
  /// Energy flows through a link only while it matters: P and S through a proposition that is
  /// false now, C through one that is true now (Maes' rule). false: every link always counts.
  bool gate_by_state = true;
};

/// Maes (1989) parameters; her blocks-world values are the defaults.
struct MaesParams {
  double pi = 20;              ///< π: mean activation level kept by normalisation; (0, 1e6]
  double phi = 20;             ///< φ: energy a true proposition injects; [0, 1e6]
  double gamma = 70;           ///< γ: energy a goal injects; (0, 1e6]
  double delta = 50;           ///< δ: energy a protected goal takes away; [0, 1e6]
  bool protect_goals = true;   ///< goals already true are protected (Maes' R(t))
  bool reset_selected = true;  ///< the selected behaviour's activation is set to 0 after selection
};

/// Selection: the executable behaviour with the largest activation above θ; θ lowered if none.
struct SelectionParams {
  double threshold = 1.0;      ///< θ (nominal); (0, 1e6]. Maes default 45
  double reduction = 0.1;      ///< fraction θ is lowered by each time nothing qualifies; (0, 1)
  int max_reductions = 100;    ///< bound on lowerings per step; [0, 10000]. Maes default 1 (one per time step)
};

struct NetworkParams {
  Variant variant = Variant::Paper;
  PaperParams paper;
  MaesParams maes;
  SelectionParams selection;
};

/// The default selection parameters of a variant (the paper's or Maes').
[[nodiscard]] SelectionParams default_selection(Variant variant);
/// "paper" or "maes", as module files write it.
[[nodiscard]] const char* to_string(Variant variant);

/// A behaviour's activation split by where the energy came from; the parts sum to it.
struct ActivationParts {
  double carried = 0;          ///< kept from the last step (paper: carry_over·A(t−1); Maes: α(t−1))
  double environment = 0;      ///< Eq. (1) w_e Σ E_{i,n}; Maes: input from the state
  double goal = 0;             ///< Eq. (1) w_g Σ G_{i,m}; Maes: input from the goals
  double protection = 0;       ///< Maes: taken away by protected goals (≤ 0); paper: 0
  double predecessors = 0;     ///< via predecessor terms: backward energy from behaviours i would enable (w_p)
  double successors = 0;       ///< via successor terms: forward energy from executable behaviours that enable i (w_s)
  double conflictors = 0;      ///< inhibition, signed (≤ 0 for positive activations; w_c)
  double normalisation = 0;    ///< Maes: change made by clamping at 0 and scaling to mean π; paper: 0
  [[nodiscard]] double total() const {
    return carried + environment + goal + protection + predecessors + successors + conflictors + normalisation;
  }
};

struct BehaviourReport {
  double activation = 0;       ///< the value selection compared (before Maes' reset of the winner)
  ActivationParts parts;
  bool executable = false;     ///< every precondition true
};

/// What one step did.
struct StepReport {
  std::vector<BehaviourReport> behaviours;  ///< per behaviour, declaration order
  double threshold = 0;        ///< θ the winner passed, or the lowest θ reached when none did
  int reductions = 0;          ///< times θ was lowered in this step
  std::optional<BehaviourId> selected;
};

class Network;

/// The mutable half: what changes each step. Make one with Network::make_state().
struct NetworkState {
  std::vector<double> activation;  ///< after the last step: the input of the next (A(t−1))
  double threshold = 0;            ///< current θ: nominal, or lowered while nothing was selected
  StepReport report;               ///< the last step's report
  /// Scratch buffers sized once (no allocation per step).
  std::vector<double> scratch_current, scratch_next, scratch_pull;
  std::vector<std::uint8_t> scratch_open_successor, scratch_open_predecessor, scratch_open_conflictor;
};

/// One behaviour network: the const model. Links are derived from the lists at construction.
class Network {
 public:
  /// Derives the links; throws std::invalid_argument when a list names a proposition outside the
  /// vocabulary, two behaviours share a name, or a goal proposition is in no add list (the
  /// loader reports these with file and line first).
  Network(std::shared_ptr<const Vocabulary> vocabulary, std::string name, std::vector<Behaviour> behaviours,
          Goal goal, NetworkParams params = {});

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const Vocabulary& vocabulary() const { return *vocabulary_; }
  [[nodiscard]] const std::shared_ptr<const Vocabulary>& vocabulary_ptr() const { return vocabulary_; }
  [[nodiscard]] std::size_t size() const { return behaviours_.size(); }
  /// Successor, predecessor and conflictor links together.
  [[nodiscard]] std::size_t links() const { return successors_.size() + predecessors_.size() + conflictors_.size(); }
  [[nodiscard]] std::span<const Behaviour> behaviours() const { return behaviours_; }
  [[nodiscard]] const Behaviour& behaviour(BehaviourId id) const { return behaviours_[id]; }
  [[nodiscard]] std::optional<BehaviourId> find(std::string_view name) const;
  [[nodiscard]] const Goal& goal() const { return goal_; }
  [[nodiscard]] const NetworkParams& params() const { return params_; }

  /// All links of a kind, ordered by (from, to).
  [[nodiscard]] std::span<const SuccessorLink> successor_links() const { return successors_; }
  [[nodiscard]] std::span<const PredecessorLink> predecessor_links() const { return predecessors_; }
  [[nodiscard]] std::span<const ConflictorLink> conflictor_links() const { return conflictors_; }
  /// The links leaving behaviour `id` (its successors, predecessors, conflictors).
  [[nodiscard]] std::span<const SuccessorLink> successors(BehaviourId id) const;
  [[nodiscard]] std::span<const PredecessorLink> predecessors(BehaviourId id) const;
  [[nodiscard]] std::span<const ConflictorLink> conflictors(BehaviourId id) const;

  [[nodiscard]] bool executable(BehaviourId id, const PropositionTable& truth) const;

  /// A fresh state: initial activations, nominal threshold, buffers sized.
  [[nodiscard]] NetworkState make_state() const;
  /// Resets `state` to what make_state() gives, keeping its buffers.
  void reset(NetworkState& state) const;

  /// One step: induction and exchange (or Maes' update), then selection. `truth` must have the
  /// vocabulary's size and its derived propositions computed (Propositions::derive). Returns
  /// state.report.
  const StepReport& step(const PropositionTable& truth, NetworkState& state) const;

 private:
  void step_paper(const PropositionTable& truth, NetworkState& state) const;
  void step_maes(const PropositionTable& truth, NetworkState& state) const;
  void open_links(const PropositionTable& truth, NetworkState& state) const;
  void select(NetworkState& state) const;

  std::shared_ptr<const Vocabulary> vocabulary_;
  std::string name_;
  std::vector<Behaviour> behaviours_;
  Goal goal_;
  NetworkParams params_;

  // Links, sorted by `from`, with per-behaviour offsets (CSR): cost grows with links, not n².
  std::vector<SuccessorLink> successors_;
  std::vector<PredecessorLink> predecessors_;
  std::vector<ConflictorLink> conflictors_;
  std::vector<std::uint32_t> successor_begin_, predecessor_begin_, conflictor_begin_;
  /// For conflictor link k (x → y): the index of y → x, or -1 (Maes' mutual-conflict rule).
  std::vector<std::int32_t> conflictor_reverse_;

  // Per behaviour: goal propositions in its add list and in its delete list.
  std::vector<PropositionList> goal_adds_, goal_deletes_;
  // Maes: per proposition, how many behaviours have it in their precondition (#M), add (#A)
  // and delete (#U) lists.
  std::vector<std::uint32_t> in_preconditions_, in_add_lists_, in_delete_lists_;
};

}  // namespace officebot::behaviour
