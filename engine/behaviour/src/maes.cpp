// Maes (1989), "How to do the right thing", Connection Science 1(3): the activation update of
// her mathematical model, one pass per time step. docs/model.md writes every term out.
#include <algorithm>

#include "officebot/behaviour/network.hpp"

namespace officebot::behaviour {

void Network::step_maes(const PropositionTable& truth, NetworkState& state) const {
  const MaesParams& m = params_.maes;
  const std::size_t n = behaviours_.size();
  auto& reports = state.report.behaviours;
  const std::vector<double>& alpha = state.activation;  // α(t−1)
  std::vector<double>& taken = state.scratch_pull;
  const double phi_over_gamma = m.phi / m.gamma;
  const double delta_over_gamma = m.delta / m.gamma;

  // takesaway(x, y): a conflictor link x → y (c_x ∩ d_y) through true propositions. x spares y
  // when y is stronger and conflicts with x too (through a true proposition); never more than α_y.
  std::fill(taken.begin(), taken.end(), 0.0);
  for (std::size_t k = 0; k < conflictors_.size(); ++k) {
    const ConflictorLink& l = conflictors_[k];
    const double d_y = static_cast<double>(behaviours_[l.to].delete_list.size());
    double amount = 0;
    for (PropositionId p : l.via) {
      if (truth[p]) amount += alpha[l.from] * delta_over_gamma / (in_delete_lists_[p] * d_y);
    }
    if (amount <= 0) continue;
    const std::int32_t back = conflictor_reverse_[k];
    if (alpha[l.from] < alpha[l.to] && back >= 0) {
      const auto& back_via = conflictors_[static_cast<std::size_t>(back)].via;
      if (std::any_of(back_via.begin(), back_via.end(), [&](PropositionId p) { return truth[p]; })) continue;
    }
    taken[l.to] += std::min(amount, std::max(alpha[l.to], 0.0));
  }

  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Behaviour& b = behaviours_[i];
    ActivationParts& parts = reports[i].parts;
    const double c_i = static_cast<double>(b.preconditions.size());
    const double a_i = static_cast<double>(b.add_list.size());
    const double d_i = static_cast<double>(b.delete_list.size());
    parts.carried = alpha[i];
    // Input from the state: φ / (#M(p) · #c_i) per true precondition p.
    for (PropositionId p : b.preconditions) {
      if (truth[p]) parts.environment += m.phi / (in_preconditions_[p] * c_i);
    }
    // Input from the goals: γ / (#A(g) · #a_i) per goal g not yet achieved in i's add list.
    for (PropositionId g : goal_adds_[i]) {
      if (!truth[g]) parts.goal += m.gamma / (in_add_lists_[g] * a_i);
    }
    // Taken away by protected goals: δ / (#U(g) · #d_i) per achieved goal in i's delete list.
    if (m.protect_goals) {
      for (PropositionId g : goal_deletes_[i]) {
        if (truth[g]) parts.protection -= m.delta / (in_delete_lists_[g] * d_i);
      }
    }
    // Backward: a non-executable successor j gives α_j / (#A(p) · #a_i) per false p ∈ c_j ∩ a_i.
    for (std::uint32_t k = successor_begin_[i]; k < successor_begin_[i + 1]; ++k) {
      const SuccessorLink& l = successors_[k];
      if (reports[l.to].executable) continue;
      for (PropositionId p : l.via) {
        if (!truth[p]) parts.predecessors += alpha[l.to] / (in_add_lists_[p] * a_i);
      }
    }
    // Forward: an executable predecessor j gives α_j · φ/γ / (#M(p) · #c_i) per false p ∈ a_j ∩ c_i.
    for (std::uint32_t k = predecessor_begin_[i]; k < predecessor_begin_[i + 1]; ++k) {
      const PredecessorLink& l = predecessors_[k];
      if (!reports[l.to].executable) continue;
      for (PropositionId p : l.via) {
        if (!truth[p]) parts.successors += alpha[l.to] * phi_over_gamma / (in_preconditions_[p] * c_i);
      }
    }
    parts.conflictors = -taken[i];
    const double raw = parts.carried + parts.environment + parts.goal + parts.protection + parts.predecessors +
                       parts.successors + parts.conflictors;
    reports[i].activation = raw;  // until normalised below
    sum += std::max(raw, 0.0);
  }

  // Decay: activations stay non-negative and are scaled so that their mean is π.
  const double scale = sum > 0 ? m.pi * static_cast<double>(n) / sum : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = reports[i].activation;
    const double final_value = std::max(raw, 0.0) * scale;
    reports[i].parts.normalisation = final_value - raw;
    reports[i].activation = final_value;
    state.activation[i] = final_value;
  }
}

}  // namespace officebot::behaviour
