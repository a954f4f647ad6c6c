#include "officebot/behaviour/network.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <utility>

namespace officebot::behaviour {
namespace {

bool contains(const PropositionList& list, PropositionId p) {
  return std::find(list.begin(), list.end(), p) != list.end();
}

bool any_true(const PropositionList& list, const PropositionTable& truth) {
  return std::any_of(list.begin(), list.end(), [&](PropositionId p) { return truth[p]; });
}

bool any_false(const PropositionList& list, const PropositionTable& truth) {
  return std::any_of(list.begin(), list.end(), [&](PropositionId p) { return !truth[p]; });
}

void check_list(const PropositionList& list, std::size_t vocabulary_size, const std::string& what) {
  for (std::size_t a = 0; a < list.size(); ++a) {
    if (list[a] >= vocabulary_size) throw std::invalid_argument(what + " names a proposition outside the vocabulary");
    for (std::size_t b = 0; b < a; ++b) {
      if (list[a] == list[b]) throw std::invalid_argument(what + " lists a proposition twice");
    }
  }
}

/// For each proposition, the behaviours whose `list` holds it (ascending).
std::vector<std::vector<BehaviourId>> index_by(const std::vector<Behaviour>& behaviours, std::size_t vocabulary_size,
                                               PropositionList Behaviour::*list) {
  std::vector<std::vector<BehaviourId>> index(vocabulary_size);
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    for (PropositionId p : behaviours[i].*list) index[p].push_back(static_cast<BehaviourId>(i));
  }
  return index;
}

/// Links from every behaviour i to every j ≠ i sharing a proposition of `from_list(i)` with
/// `to_list(j)`, grouped per pair, ordered by (from, to); `begin` receives per-behaviour offsets.
template <class Link>
std::vector<Link> derive_links(const std::vector<Behaviour>& behaviours, PropositionList Behaviour::*from_list,
                               const std::vector<std::vector<BehaviourId>>& to_index,
                               std::vector<std::uint32_t>& begin) {
  std::vector<Link> links;
  std::vector<std::pair<BehaviourId, PropositionId>> pairs;
  begin.assign(behaviours.size() + 1, 0);
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    begin[i] = static_cast<std::uint32_t>(links.size());
    pairs.clear();
    // The propositions keep the order of i's list within each pair.
    for (PropositionId p : behaviours[i].*from_list) {
      for (BehaviourId j : to_index[p]) {
        if (j != i) pairs.emplace_back(j, p);
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (k == 0 || pairs[k].first != pairs[k - 1].first) {
        links.push_back(Link{static_cast<BehaviourId>(i), pairs[k].first, {}});
      }
      links.back().via.push_back(pairs[k].second);
    }
  }
  begin[behaviours.size()] = static_cast<std::uint32_t>(links.size());
  return links;
}

}  // namespace

const char* to_string(Variant variant) { return variant == Variant::Maes ? "maes" : "paper"; }

SelectionParams default_selection(Variant variant) {
  if (variant == Variant::Maes) return SelectionParams{45.0, 0.1, 1};
  return SelectionParams{};
}

Network::Network(std::shared_ptr<const Vocabulary> vocabulary, std::string name, std::vector<Behaviour> behaviours,
                 Goal goal, NetworkParams params)
    : vocabulary_(std::move(vocabulary)),
      name_(std::move(name)),
      behaviours_(std::move(behaviours)),
      goal_(std::move(goal)),
      params_(params) {
  if (!vocabulary_) throw std::invalid_argument("network '" + name_ + "' has no vocabulary");
  const std::size_t np = vocabulary_->propositions.size();
  if (behaviours_.empty()) throw std::invalid_argument("network '" + name_ + "' has no behaviours");
  if (behaviours_.size() > 0x7FFFFFFF) throw std::invalid_argument("network '" + name_ + "' is too large");
  if (goal_.empty()) throw std::invalid_argument("network '" + name_ + "' has no goal");
  check_list(goal_, np, "the goal of '" + name_ + "'");
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    const Behaviour& b = behaviours_[i];
    for (std::size_t k = 0; k < i; ++k) {
      if (behaviours_[k].name == b.name) throw std::invalid_argument("duplicate behaviour '" + b.name + "'");
    }
    check_list(b.preconditions, np, "the preconditions of '" + b.name + "'");
    check_list(b.add_list, np, "the add list of '" + b.name + "'");
    check_list(b.delete_list, np, "the delete list of '" + b.name + "'");
    if (b.action.delegates()) {
      if (b.action.primitive != Action::kNoPrimitive) {
        throw std::invalid_argument("behaviour '" + b.name + "' both delegates and drives a primitive");
      }
    } else {
      if (b.action.primitive >= vocabulary_->primitives.size()) {
        throw std::invalid_argument("behaviour '" + b.name + "' has no action (or an unknown primitive)");
      }
      if (b.action.parameters.size() != vocabulary_->primitives[b.action.primitive].parameters.size()) {
        throw std::invalid_argument("behaviour '" + b.name + "' gives the wrong number of primitive parameters");
      }
    }
  }
  for (PropositionId g : goal_) {
    const bool achievable = std::any_of(behaviours_.begin(), behaviours_.end(),
                                        [g](const Behaviour& b) { return contains(b.add_list, g); });
    if (!achievable) {
      throw std::invalid_argument("goal '" + vocabulary_->propositions.name(g) + "' of '" + name_ +
                                  "' is in no behaviour's add list");
    }
  }
  if (params_.paper.rounds < 1) throw std::invalid_argument("network '" + name_ + "': rounds must be >= 1");
  if (params_.maes.gamma <= 0 || params_.maes.pi <= 0) {
    throw std::invalid_argument("network '" + name_ + "': Maes' pi and gamma must be > 0");
  }
  if (params_.selection.threshold <= 0 || params_.selection.reduction <= 0 || params_.selection.reduction >= 1 ||
      params_.selection.max_reductions < 0) {
    throw std::invalid_argument("network '" + name_ + "': bad selection parameters");
  }

  // Links from the lists (Maes 1989): successor add_i ∩ pre_j, predecessor pre_i ∩ add_j,
  // conflictor pre_i ∩ del_j; never a link from a behaviour to itself.
  const auto by_pre = index_by(behaviours_, np, &Behaviour::preconditions);
  const auto by_add = index_by(behaviours_, np, &Behaviour::add_list);
  const auto by_del = index_by(behaviours_, np, &Behaviour::delete_list);
  successors_ = derive_links<SuccessorLink>(behaviours_, &Behaviour::add_list, by_pre, successor_begin_);
  predecessors_ = derive_links<PredecessorLink>(behaviours_, &Behaviour::preconditions, by_add, predecessor_begin_);
  conflictors_ = derive_links<ConflictorLink>(behaviours_, &Behaviour::preconditions, by_del, conflictor_begin_);

  conflictor_reverse_.assign(conflictors_.size(), -1);
  for (std::size_t k = 0; k < conflictors_.size(); ++k) {
    const auto out = conflictors(conflictors_[k].to);
    const BehaviourId back_to = conflictors_[k].from;
    const auto it = std::lower_bound(out.begin(), out.end(), back_to,
                                     [](const ConflictorLink& l, BehaviourId to) { return l.to < to; });
    if (it != out.end() && it->to == back_to) conflictor_reverse_[k] = static_cast<std::int32_t>(&*it - conflictors_.data());
  }

  goal_adds_.resize(behaviours_.size());
  goal_deletes_.resize(behaviours_.size());
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    for (PropositionId p : behaviours_[i].add_list) {
      if (contains(goal_, p)) goal_adds_[i].push_back(p);
    }
    for (PropositionId p : behaviours_[i].delete_list) {
      if (contains(goal_, p)) goal_deletes_[i].push_back(p);
    }
  }
  in_preconditions_.resize(np);
  in_add_lists_.resize(np);
  in_delete_lists_.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    in_preconditions_[p] = static_cast<std::uint32_t>(by_pre[p].size());
    in_add_lists_[p] = static_cast<std::uint32_t>(by_add[p].size());
    in_delete_lists_[p] = static_cast<std::uint32_t>(by_del[p].size());
  }
}

std::optional<BehaviourId> Network::find(std::string_view behaviour_name) const {
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    if (behaviours_[i].name == behaviour_name) return static_cast<BehaviourId>(i);
  }
  return std::nullopt;
}

std::span<const SuccessorLink> Network::successors(BehaviourId id) const {
  return std::span(successors_).subspan(successor_begin_[id], successor_begin_[id + 1] - successor_begin_[id]);
}
std::span<const PredecessorLink> Network::predecessors(BehaviourId id) const {
  return std::span(predecessors_).subspan(predecessor_begin_[id], predecessor_begin_[id + 1] - predecessor_begin_[id]);
}
std::span<const ConflictorLink> Network::conflictors(BehaviourId id) const {
  return std::span(conflictors_).subspan(conflictor_begin_[id], conflictor_begin_[id + 1] - conflictor_begin_[id]);
}

bool Network::executable(BehaviourId id, const PropositionTable& truth) const {
  const auto& pre = behaviours_[id].preconditions;
  return std::all_of(pre.begin(), pre.end(), [&](PropositionId p) { return truth[p]; });
}

NetworkState Network::make_state() const {
  NetworkState s;
  const std::size_t n = behaviours_.size();
  s.report.behaviours.resize(n);
  s.scratch_current.resize(n);
  s.scratch_next.resize(n);
  s.scratch_pull.resize(n);
  s.scratch_open_successor.resize(successors_.size());
  s.scratch_open_predecessor.resize(predecessors_.size());
  s.scratch_open_conflictor.resize(conflictors_.size());
  reset(s);
  return s;
}

void Network::reset(NetworkState& state) const {
  state.activation.resize(behaviours_.size());
  for (std::size_t i = 0; i < behaviours_.size(); ++i) state.activation[i] = behaviours_[i].activation;
  state.threshold = params_.selection.threshold;
  for (auto& r : state.report.behaviours) r = BehaviourReport{};
  state.report.threshold = state.threshold;
  state.report.reductions = 0;
  state.report.selected.reset();
}

const StepReport& Network::step(const PropositionTable& truth, NetworkState& state) const {
  assert(truth.size() == vocabulary_->propositions.size());
  assert(state.scratch_current.size() == behaviours_.size());
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    BehaviourReport& r = state.report.behaviours[i];
    r.parts = ActivationParts{};
    r.executable = executable(static_cast<BehaviourId>(i), truth);
  }
  if (params_.variant == Variant::Maes) {
    step_maes(truth, state);
  } else {
    step_paper(truth, state);
  }
  select(state);
  if (params_.variant == Variant::Maes && params_.maes.reset_selected && state.report.selected) {
    state.activation[*state.report.selected] = 0.0;
  }
  return state.report;
}

void Network::open_links(const PropositionTable& truth, NetworkState& state) const {
  const bool gate = params_.paper.gate_by_state;
  const auto& reports = state.report.behaviours;
  // P: i takes back from j it would enable, through a precondition of j not yet true.
  for (std::size_t k = 0; k < successors_.size(); ++k) {
    state.scratch_open_successor[k] = !gate || any_false(successors_[k].via, truth);
  }
  // S: i takes from an executable j that would make one of i's false preconditions true.
  for (std::size_t k = 0; k < predecessors_.size(); ++k) {
    const auto& l = predecessors_[k];
    state.scratch_open_predecessor[k] = reports[l.to].executable && (!gate || any_false(l.via, truth));
  }
  // C: j (conflictor link j → i) inhibits i while the precondition i would destroy holds.
  for (std::size_t k = 0; k < conflictors_.size(); ++k) {
    state.scratch_open_conflictor[k] = !gate || any_true(conflictors_[k].via, truth);
  }
}

void Network::step_paper(const PropositionTable& truth, NetworkState& state) const {
  const PaperParams& w = params_.paper;
  const std::size_t n = behaviours_.size();
  auto& reports = state.report.behaviours;
  std::vector<double>& cur = state.scratch_current;
  std::vector<double>& next = state.scratch_next;
  // Σ_j C_{i,j} A_j per behaviour i (C_{i,j} = 1 on the open conflictor link j → i), gathered
  // from the links' side before each round's sums of P and S.
  std::vector<double>& sum_c = state.scratch_pull;

  // Eq. (1): induction from the environment and the goal, over what carries over.
  for (std::size_t i = 0; i < n; ++i) {
    const Behaviour& b = behaviours_[i];
    ActivationParts& parts = reports[i].parts;
    int e = 0;
    for (PropositionId p : b.preconditions) e += truth[p] ? 1 : 0;
    int g = 0;
    for (PropositionId p : goal_adds_[i]) g += truth[p] ? 0 : 1;
    parts.carried = w.carry_over * state.activation[i];
    parts.environment = w.environment * e;
    parts.goal = w.goal * g;
    cur[i] = parts.carried + parts.environment + parts.goal;
  }

  // Eq. (2): synchronous exchange; every round reads only the previous round's activations.
  open_links(truth, state);
  for (int round = 0; round < w.rounds; ++round) {
    std::fill(sum_c.begin(), sum_c.end(), 0.0);
    for (std::size_t k = 0; k < conflictors_.size(); ++k) {
      if (state.scratch_open_conflictor[k]) sum_c[conflictors_[k].to] += cur[conflictors_[k].from];
    }
    for (std::size_t i = 0; i < n; ++i) {
      // Σ_j P_{i,j} A_j: P_{i,j} = 1 on i's open successor link i → j (j sends energy back to
      // the behaviour that would enable it, along its predecessor link: hence w_p).
      double sum_p = 0;
      for (std::uint32_t k = successor_begin_[i]; k < successor_begin_[i + 1]; ++k) {
        if (state.scratch_open_successor[k]) sum_p += cur[successors_[k].to];
      }
      // Σ_j S_{i,j} A_j: S_{i,j} = 1 on i's open predecessor link i → j (j executable).
      double sum_s = 0;
      for (std::uint32_t k = predecessor_begin_[i]; k < predecessor_begin_[i + 1]; ++k) {
        if (state.scratch_open_predecessor[k]) sum_s += cur[predecessors_[k].to];
      }
      const double p = w.predecessor * sum_p;
      const double s = w.successor * sum_s;
      const double c = -w.conflictor * sum_c[i];
      ActivationParts& parts = reports[i].parts;
      parts.predecessors += p;
      parts.successors += s;
      parts.conflictors += c;
      next[i] = cur[i] + p + s + c;
    }
    std::swap(cur, next);
  }

  // The parts, summed in total()'s order, are the activation (equal to cur[i] up to rounding),
  // so a report always adds up exactly.
  for (std::size_t i = 0; i < n; ++i) {
    reports[i].activation = reports[i].parts.total();
    state.activation[i] = reports[i].activation;
  }
}

void Network::select(NetworkState& state) const {
  const SelectionParams& sel = params_.selection;
  const bool inclusive = params_.variant == Variant::Maes;  // Maes: α ≥ θ; the paper: "larger than"
  auto& report = state.report;
  std::optional<BehaviourId> best;
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    const BehaviourReport& r = report.behaviours[i];
    // Strictly larger: ties go to the behaviour declared first.
    if (r.executable && (!best || r.activation > report.behaviours[*best].activation)) {
      best = static_cast<BehaviourId>(i);
    }
  }
  double theta = state.threshold;
  int reductions = 0;
  report.selected.reset();
  if (best) {
    const double a = report.behaviours[*best].activation;
    const auto passes = [&](double t) { return inclusive ? a >= t : a > t; };
    // The best executable behaviour is the first to pass as θ falls, so lowering θ until it
    // passes selects exactly what "lower θ and select again" would.
    while (!passes(theta) && reductions < sel.max_reductions) {
      theta *= 1.0 - sel.reduction;
      ++reductions;
    }
    if (passes(theta)) report.selected = best;
  }
  report.threshold = theta;
  report.reductions = reductions;
  state.threshold = report.selected ? sel.threshold : theta;
}

}  // namespace officebot::behaviour
