#include "officebot/behaviour/dot.hpp"

#include <stdexcept>
#include <vector>

namespace officebot::behaviour {
namespace {

// A DOT double-quoted string: backslashes and quotes escaped, newlines as \n.
std::string dot_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string node_id(const Module& m, std::string_view behaviour) { return dot_string(m.name() + "/" + std::string(behaviour)); }

std::string names(const Propositions& props, const PropositionList& list) {
  std::string out;
  for (const PropositionId p : list) out += (out.empty() ? "" : ", ") + props.name(p);
  return out;
}

// The propositions of `list` that are in `goal`.
PropositionList in_goal(const PropositionList& list, const Goal& goal) {
  PropositionList out;
  for (const PropositionId p : list) {
    for (const PropositionId g : goal) {
      if (p == g) out.push_back(p);
    }
  }
  return out;
}

void write_module(std::string& out, const ModuleSet& set, const Module& m, bool whole) {
  const Propositions& props = set.vocabulary().propositions;
  const Network& n = m.network;
  out += "  subgraph " + dot_string("cluster_" + m.name()) + " {\n";
  out += "    label=" + dot_string(m.name() + (m.role == ModuleRole::Common ? " (common)" : " (task)")) + ";\n";
  out += "    style=rounded; color=gray50;\n";
  for (const Behaviour& b : n.behaviours()) {
    out += "    " + node_id(m, b.name) + " [label=" + dot_string(b.name) + ", shape=box];\n";
  }
  const std::string goal = dot_string(m.name() + "/goal");
  out += "    " + goal + " [label=" + dot_string("goal: " + names(props, n.goal())) + ", shape=ellipse, color=blue];\n";
  out += "  }\n";
  for (const SuccessorLink& l : n.successor_links()) {
    out += "  " + node_id(m, n.behaviour(l.from).name) + " -> " + node_id(m, n.behaviour(l.to).name) +
           " [label=" + dot_string(names(props, l.via)) + "];\n";
  }
  for (BehaviourId id = 0; id < n.size(); ++id) {
    const PropositionList g = in_goal(n.behaviour(id).add_list, n.goal());
    if (g.empty()) continue;
    out += "  " + node_id(m, n.behaviour(id).name) + " -> " + goal + " [label=" + dot_string(names(props, g)) +
           ", color=blue, fontcolor=blue];\n";
  }
  for (const ConflictorLink& l : n.conflictor_links()) {
    // l.from's precondition is destroyed by l.to: drawn from the destroyer to the harmed.
    out += "  " + node_id(m, n.behaviour(l.to).name) + " -> " + node_id(m, n.behaviour(l.from).name) +
           " [label=" + dot_string(names(props, l.via)) + ", style=dashed, color=red, fontcolor=red, arrowhead=tee];\n";
  }
  for (const Behaviour& b : n.behaviours()) {
    if (!b.action.delegates()) continue;
    const auto target = set.find(b.action.delegate);
    if (whole && target && !set.module(*target).network.behaviours().empty()) {
      const Module& t = set.module(*target);
      out += "  " + node_id(m, b.name) + " -> " + node_id(t, t.network.behaviours().front().name) +
             " [style=dotted, lhead=" + dot_string("cluster_" + t.name()) + ", label=\"delegates\"];\n";
    } else {
      out += "  " + dot_string("module " + b.action.delegate) + " [shape=component];\n";
      out += "  " + node_id(m, b.name) + " -> " + dot_string("module " + b.action.delegate) + " [style=dotted, label=\"delegates\"];\n";
    }
  }
}

}  // namespace

std::string to_dot(const ModuleSet& set, std::string_view only) {
  std::vector<std::size_t> order;
  if (!only.empty()) {
    const auto k = set.find(only);
    if (!k) {
      std::string known;
      for (const Module& m : set.modules()) known += (known.empty() ? "" : ", ") + m.name();
      throw std::invalid_argument("no module '" + std::string(only) + "' in " + set.name() + " (its modules: " + known + ")");
    }
    order.push_back(*k);
  } else {
    for (const ModuleRole role : {ModuleRole::Task, ModuleRole::Common}) {
      for (std::size_t k = 0; k < set.modules().size(); ++k) {
        if (set.module(k).role == role) order.push_back(k);
      }
    }
  }
  std::string out = "// " + set.name() + ": behaviour networks (officebot networks --dot; docs/networks.md)\n";
  out += "digraph " + dot_string(set.name()) + " {\n";
  out += "  compound=true; rankdir=LR; graph [fontname=\"Helvetica\"]; node [fontname=\"Helvetica\", fontsize=10]; edge [fontname=\"Helvetica\", fontsize=8];\n";
  for (const std::size_t k : order) write_module(out, set, set.module(k), only.empty());
  out += "}\n";
  return out;
}

}  // namespace officebot::behaviour
