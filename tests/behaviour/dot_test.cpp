// Tests of engine/behaviour/src/dot.cpp: the DOT graph of the shipped paper set has a node per
// behaviour and goal and an edge per derived link, and the same set gives the same bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "fixtures.hpp"
#include "officebot/behaviour/dot.hpp"
#include "officebot/behaviour/loader.hpp"

namespace officebot::behaviour {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(Dot, ThePaperSetHasANodePerBehaviourAndAnEdgePerLink) {
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  const std::string dot = to_dot(set);
  EXPECT_EQ(dot, to_dot(load_module_set(test::networks_dir() / "paper.yaml")));
  EXPECT_EQ(dot.substr(dot.find('\n') + 1, 17), "digraph \"paper\" {");  // after the comment line
  EXPECT_EQ(dot.back(), '\n');
  std::size_t behaviours = 0, successors = 0, conflictors = 0, goal_edges = 0, delegations = 0;
  for (const Module& m : set.modules()) {
    const Network& n = m.network;
    behaviours += n.size();
    successors += n.successor_links().size();
    conflictors += n.conflictor_links().size();
    for (const Behaviour& b : n.behaviours()) {
      EXPECT_EQ(count(dot, "\"" + m.name() + "/" + b.name + "\" [label=\"" + b.name + "\", shape=box]"), 1u) << b.name;
      if (b.action.delegates()) ++delegations;
      for (const PropositionId p : b.add_list) {
        if (std::find(n.goal().begin(), n.goal().end(), p) != n.goal().end()) {
          ++goal_edges;
          break;
        }
      }
    }
    EXPECT_EQ(count(dot, "subgraph \"cluster_" + m.name() + "\""), 1u) << m.name();
  }
  // The paper set: 20 behaviours in five modules; 19 successor and 5 conflictor links (step-out
  // and leave-room each delete the other's in-other-room; wait-for-person's path-clear is no
  // behaviour's precondition, and it deletes only its own person-ahead).
  EXPECT_EQ(set.modules().size(), 5u);
  EXPECT_EQ(behaviours, 20u);
  EXPECT_EQ(successors, 19u);
  EXPECT_EQ(conflictors, 5u);
  EXPECT_EQ(count(dot, "shape=box"), behaviours);
  EXPECT_EQ(count(dot, "shape=ellipse"), set.modules().size());
  EXPECT_EQ(count(dot, " -> "), successors + conflictors + goal_edges + delegations);
  EXPECT_EQ(count(dot, "arrowhead=tee"), conflictors);
  EXPECT_EQ(count(dot, "label=\"delegates\""), delegations);
  EXPECT_GE(delegations, 1u);  // find-door hands over to navigate
  // go-to-room's find-door -> centre-door passes door-seen; pass-door destroys find-door's in-corridor.
  EXPECT_EQ(count(dot, "\"go-to-room/find-door\" -> \"go-to-room/centre-door\" [label=\"door-seen\"]"), 1u);
  EXPECT_EQ(count(dot, "\"go-to-room/pass-door\" -> \"go-to-room/find-door\" [label=\"in-corridor\", style=dashed"), 1u);
}

TEST(Dot, OneModuleAloneAndAnUnknownOneRefused) {
  const ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml");
  const std::string dot = to_dot(set, "go-to-room");
  EXPECT_EQ(count(dot, "subgraph "), 1u);
  EXPECT_EQ(count(dot, "shape=box"), 5u);
  EXPECT_EQ(count(dot, "\"module navigate\" [shape=component]"), 1u);  // its delegation, to a plain node
  try {
    (void)to_dot(set, "fly");
    ADD_FAILURE() << "an unknown module was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "no module 'fly' in paper (its modules: go-to-room, find-objects, navigate, avoid-obstacles, escape)");
  }
}

}  // namespace
}  // namespace officebot::behaviour
