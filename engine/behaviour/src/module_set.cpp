#include "officebot/behaviour/module_set.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <stdexcept>

namespace officebot::behaviour {

const char* to_string(ModuleRole role) { return role == ModuleRole::Task ? "task" : "common"; }

const char* to_string(RuleCondition condition) {
  switch (condition) {
    case RuleCondition::Selects: return "selects";
    case RuleCondition::AboveThreshold: return "above-threshold";
    case RuleCondition::Delegated: return "delegated";
    case RuleCondition::TaskIdle: return "task-idle";
  }
  return "?";
}

ModuleSet::ModuleSet(std::shared_ptr<const Vocabulary> vocabulary, std::string name, std::vector<Module> modules,
                     std::vector<ArbitrationRule> rules)
    : vocabulary_(std::move(vocabulary)), name_(std::make_shared<const std::string>(std::move(name))) {
  if (!vocabulary_) throw std::invalid_argument("module set '" + *name_ + "' has no vocabulary");
  if (modules.empty()) throw std::invalid_argument("module set '" + *name_ + "' has no modules");
  if (rules.empty()) throw std::invalid_argument("module set '" + *name_ + "' has no arbitration rules");
  for (std::size_t i = 0; i < modules.size(); ++i) {
    if (modules[i].network.vocabulary_ptr() != vocabulary_) {
      throw std::invalid_argument("module '" + modules[i].name() + "' uses another vocabulary than its set");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (modules[k].name() == modules[i].name()) throw std::invalid_argument("duplicate module '" + modules[i].name() + "'");
    }
  }
  std::vector<std::vector<std::int32_t>> delegate_to(modules.size());
  for (std::size_t m = 0; m < modules.size(); ++m) {
    const Network& net = modules[m].network;
    delegate_to[m].assign(net.size(), -1);
    for (std::size_t b = 0; b < net.size(); ++b) {
      const Action& action = net.behaviour(static_cast<BehaviourId>(b)).action;
      if (!action.delegates()) continue;
      const std::string who = "behaviour '" + net.behaviour(static_cast<BehaviourId>(b)).name + "' of '" + net.name() + "'";
      if (modules[m].role != ModuleRole::Task) throw std::invalid_argument(who + " delegates, but only task modules may");
      const auto target = std::find_if(modules.begin(), modules.end(),
                                       [&](const Module& x) { return x.name() == action.delegate; });
      if (target == modules.end()) throw std::invalid_argument(who + " delegates to unknown module '" + action.delegate + "'");
      if (target->role != ModuleRole::Common) {
        throw std::invalid_argument(who + " delegates to '" + action.delegate + "', which is not a common module");
      }
      delegate_to[m][b] = static_cast<std::int32_t>(target - modules.begin());
    }
  }
  for (const ArbitrationRule& r : rules) {
    if (r.module != ArbitrationRule::kActiveTask && r.module >= modules.size()) {
      throw std::invalid_argument("an arbitration rule of '" + *name_ + "' names a module outside the set");
    }
  }
  modules_ = std::make_shared<const std::vector<Module>>(std::move(modules));
  rules_ = std::make_shared<const std::vector<ArbitrationRule>>(std::move(rules));
  delegate_to_ = std::make_shared<const std::vector<std::vector<std::int32_t>>>(std::move(delegate_to));
  states_.reserve(modules_->size());
  for (const Module& m : *modules_) states_.push_back(m.network.make_state());
  truth_ = PropositionTable(vocabulary_->propositions.size());
}

std::optional<std::size_t> ModuleSet::find(std::string_view module_name) const {
  for (std::size_t i = 0; i < modules_->size(); ++i) {
    if ((*modules_)[i].name() == module_name) return i;
  }
  return std::nullopt;
}

void ModuleSet::set_domain(std::string_view domain_name, std::vector<std::string> values) {
  const bool known = std::any_of(std::begin(kParameterDomains), std::end(kParameterDomains),
                                 [&](const ParameterDomainInfo& d) { return domain_name == d.name; });
  if (!known) throw std::invalid_argument("unknown parameter domain '" + std::string(domain_name) + "' (known: rooms)");
  for (auto& [name, v] : domains_) {
    if (name == domain_name) {
      v = std::move(values);
      return;
    }
  }
  domains_.emplace_back(std::string(domain_name), std::move(values));
}

std::span<const std::string> ModuleSet::domain(std::string_view domain_name) const {
  for (const auto& [name, v] : domains_) {
    if (name == domain_name) return v;
  }
  return {};
}

std::optional<std::string> ModuleSet::refusal(std::string_view module_name, const std::vector<Binding>& bindings) const {
  const auto index = find(module_name);
  if (!index) return "no module '" + std::string(module_name) + "' in set '" + *name_ + "'";
  const Module& m = (*modules_)[*index];
  if (m.role != ModuleRole::Task) return "module '" + m.name() + "' is a common module; only task modules are activated";
  for (const ModuleParameter& p : m.parameters) {
    const auto it = std::find_if(bindings.begin(), bindings.end(), [&](const Binding& b) { return b.name == p.name; });
    if (it == bindings.end()) return "module '" + m.name() + "' needs parameter '" + p.name + "'";
    if (!p.domain.empty()) {
      const auto values = domain(p.domain);
      if (std::find(values.begin(), values.end(), it->value) == values.end()) {
        const auto info = std::find_if(std::begin(kParameterDomains), std::end(kParameterDomains),
                                       [&](const ParameterDomainInfo& d) { return p.domain == d.name; });
        const std::string what = info != std::end(kParameterDomains) ? info->what : p.domain;
        if (values.empty()) {
          return "parameter '" + p.name + "' of '" + m.name() + "' takes one of " + what + ", but none were given (domain '" +
                 p.domain + "' not filled), got '" + it->value + "'";
        }
        std::string list;
        for (const auto& v : values) list += (list.empty() ? "" : ", ") + v;
        return "parameter '" + p.name + "' of '" + m.name() + "' must be one of " + what + " (" + list + "), got '" +
               it->value + "'";
      }
    } else if (p.labels.empty()) {
      long v = 0;
      const auto* first = it->value.data();
      const auto* last = first + it->value.size();
      const auto [end, ec] = std::from_chars(first, last, v);
      if (ec != std::errc{} || end != last || v < p.min || v > p.max) {
        return "parameter '" + p.name + "' of '" + m.name() + "' must be an integer in [" + std::to_string(p.min) + ", " +
               std::to_string(p.max) + "], got '" + it->value + "'";
      }
    } else if (std::find(p.labels.begin(), p.labels.end(), it->value) == p.labels.end()) {
      return "parameter '" + p.name + "' of '" + m.name() + "' cannot be '" + it->value + "'";
    }
  }
  for (const Binding& b : bindings) {
    const bool known = std::any_of(m.parameters.begin(), m.parameters.end(),
                                   [&](const ModuleParameter& p) { return p.name == b.name; });
    const auto same = std::count_if(bindings.begin(), bindings.end(), [&](const Binding& x) { return x.name == b.name; });
    if (!known) return "module '" + m.name() + "' has no parameter '" + b.name + "'";
    if (same > 1) return "parameter '" + b.name + "' is bound twice";
  }
  return std::nullopt;
}

void ModuleSet::activate(std::string_view module_name, std::vector<Binding> bindings) {
  if (auto why = refusal(module_name, bindings)) throw std::invalid_argument(*why);
  const std::size_t index = *find(module_name);
  const Module& m = (*modules_)[index];
  // Bind every declared parameter exactly once, in declaration order.
  std::vector<Binding> ordered;
  ordered.reserve(m.parameters.size());
  for (const ModuleParameter& p : m.parameters) {
    ordered.push_back(*std::find_if(bindings.begin(), bindings.end(), [&](const Binding& b) { return b.name == p.name; }));
  }
  active_ = index;
  bindings_ = std::move(ordered);
  m.network.reset(states_[index]);
}

void ModuleSet::deactivate() {
  active_.reset();
  bindings_.clear();
}

void ModuleSet::reset() {
  deactivate();
  for (std::size_t i = 0; i < modules_->size(); ++i) (*modules_)[i].network.reset(states_[i]);
  truth_.clear();
  decision_ = Decision{};
}

bool ModuleSet::delegates(std::size_t module_index, BehaviourId behaviour) const {
  return (*delegate_to_)[module_index][behaviour] >= 0;
}

const Decision& ModuleSet::step(const PropositionTable& observed) {
  assert(observed.size() == truth_.size());
  truth_ = observed;  // same size: no allocation
  vocabulary_->propositions.derive(truth_);

  const auto& modules = *modules_;
  std::size_t work = 0;
  for (std::size_t i = 0; i < modules.size(); ++i) {
    if (modules[i].role == ModuleRole::Common || active_ == i) {
      modules[i].network.step(truth_, states_[i]);
      work += modules[i].network.size() + modules[i].network.links();
    }
  }

  decision_ = Decision{};
  decision_.work = work;
  decision_.task = active_;
  std::optional<std::size_t> delegated_to;
  if (active_) {
    decision_.task_behaviour = states_[*active_].report.selected;
    if (decision_.task_behaviour) {
      const std::int32_t target = (*delegate_to_)[*active_][*decision_.task_behaviour];
      if (target >= 0) delegated_to = static_cast<std::size_t>(target);
    }
  }

  // The first rule that fires names the winner.
  const auto& rules = *rules_;
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const ArbitrationRule& rule = rules[k];
    const std::optional<std::size_t> m = rule.module == ArbitrationRule::kActiveTask ? active_ : rule.module;
    if (!m || (modules[*m].role == ModuleRole::Task && active_ != m)) continue;  // not running this step
    const StepReport& report = states_[*m].report;
    if (!report.selected || delegates(*m, *report.selected)) continue;
    bool fires = false;
    switch (rule.when) {
      case RuleCondition::Selects: fires = true; break;
      case RuleCondition::AboveThreshold: fires = report.reductions == 0; break;
      case RuleCondition::Delegated: fires = delegated_to == m; break;
      case RuleCondition::TaskIdle: fires = !decision_.task_behaviour; break;
    }
    if (!fires) continue;
    decision_.module = m;
    decision_.behaviour = report.selected;
    decision_.action = &modules[*m].network.behaviour(*report.selected).action;
    decision_.rule = k;
    decision_.why = rule.why;
    break;
  }
  return decision_;
}

}  // namespace officebot::behaviour
