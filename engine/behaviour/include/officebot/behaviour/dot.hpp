#pragma once
/// \file A module set's behaviour networks as a Graphviz DOT graph (`officebot networks --dot`,
/// docs/networks.md, "Drawing the networks").
///
/// One cluster per module (task modules first, in file order), its behaviours as boxes and its
/// goal as an ellipse. Edges are the network's own derived links, labelled with the propositions
/// they pass:
/// - successor links i → j (add_i ∩ pre_j: i would enable j), solid;
/// - goal links i → goal (add_i ∩ goal), solid blue;
/// - conflictor links, drawn from the behaviour that destroys to the one it harms (j → i for
///   pre_i ∩ del_j), dashed red with a tee head;
/// - delegations (a behaviour that hands over to a common module), dotted, into that module's cluster.
/// Predecessor links are the successor links reversed and are not drawn twice. The text is a
/// function of the set alone (no addresses, no time), so the same file gives the same bytes.
#include <string>
#include <string_view>

#include "officebot/behaviour/module_set.hpp"

namespace officebot::behaviour {

/// The whole set, or only the module named `only` (its delegations then point at a plain node
/// for the common module). Throws std::invalid_argument for an unknown module name.
[[nodiscard]] std::string to_dot(const ModuleSet& set, std::string_view only = {});

}  // namespace officebot::behaviour
