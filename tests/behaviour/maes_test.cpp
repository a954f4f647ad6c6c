// Tests of engine/behaviour/src/maes.cpp: Maes' (1989) update against numbers worked by hand.
#include <gtest/gtest.h>

#include <numeric>

#include "fixtures.hpp"
#include "officebot/behaviour/module_set.hpp"
#include "officebot/behaviour/network.hpp"

namespace officebot::behaviour {
namespace {

constexpr PropositionId P = 0, Q = 1, R = 2, G = 4, H = 5;

Behaviour make(std::string name, PropositionList pre, PropositionList add, PropositionList del, double activation) {
  Behaviour b;
  b.name = std::move(name);
  b.preconditions = std::move(pre);
  b.add_list = std::move(add);
  b.delete_list = std::move(del);
  b.activation = activation;
  b.action.primitive = 1;  // idle
  return b;
}

NetworkParams maes(double pi, double phi, double gamma, double delta, double theta) {
  NetworkParams np;
  np.variant = Variant::Maes;
  np.maes = MaesParams{pi, phi, gamma, delta, true, true};
  np.selection = SelectionParams{theta, 0.1, 1};
  return np;
}

// m0: pre {p}    add {q} del {}   α(t−1) = 10
// m1: pre {q}    add {g} del {p}  α(t−1) = 20
// m2: pre {p, r} add {g} del {q}  α(t−1) = 5
// goal {g}; state {p}; π = 10, φ = 20, γ = 40, δ = 30, θ = 10. Only m0 is executable.
// Counts: #M(p) = 2 (m0, m2), #M(q) = 1, #A(q) = 1, #A(g) = 2, #U(p) = 1, #U(q) = 1.
//   input from state:  m0: φ/(#M(p)·#c0) = 20/(2·1) = 10;  m2: 20/(2·2) = 5 (r false)
//   input from goals:  m1, m2: γ/(#A(g)·#a) = 40/(2·1) = 20 each
//   backward:  m1 (not executable) gives m0, via q (false): α1/(#A(q)·#a0) = 20/1 = 20
//   forward:   m0 (executable) gives m1, via q (false): α0·(φ/γ)/(#M(q)·#c1) = 10·0.5 = 5
//   takes away (via true p ∈ c_x ∩ d_y):
//     m0 → m1: α0·(δ/γ)/(#U(p)·#d1) = 10·0.75 = 7.5 (m1 does not conflict with m0)
//     m2 → m1: α2·0.75 = 3.75 (m1 conflicts with m2 only via q, which is false: no exception)
//     m1 → m2 via q: q false, nothing
//   raw: m0 = 10 + 10 + 20 = 40;  m1 = 20 + 20 + 5 − 11.25 = 33.75;  m2 = 5 + 5 + 20 = 30
//   decay to mean π: sum 103.75 → ×30/103.75: m0 = 960/83, m1 = 810/83, m2 = 720/83
// m0 (≈ 11.566) ≥ θ: selected, and its activation is reset to 0 for the next step.
TEST(MaesStep, MatchesTheHandWorkedUpdate) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "maes",
                    {make("m0", {P}, {Q}, {}, 10), make("m1", {Q}, {G}, {P}, 20), make("m2", {P, R}, {G}, {Q}, 5)}, {G},
                    maes(10, 20, 40, 30, 10));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p"}), state);
  EXPECT_NEAR(r.behaviours[0].activation, 960.0 / 83.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].activation, 810.0 / 83.0, 1e-9);
  EXPECT_NEAR(r.behaviours[2].activation, 720.0 / 83.0, 1e-9);
  const ActivationParts& m0 = r.behaviours[0].parts;
  EXPECT_NEAR(m0.carried, 10.0, 1e-9);
  EXPECT_NEAR(m0.environment, 10.0, 1e-9);
  EXPECT_NEAR(m0.predecessors, 20.0, 1e-9);
  EXPECT_NEAR(m0.normalisation, 960.0 / 83.0 - 40.0, 1e-9);
  const ActivationParts& m1 = r.behaviours[1].parts;
  EXPECT_NEAR(m1.goal, 20.0, 1e-9);
  EXPECT_NEAR(m1.successors, 5.0, 1e-9);
  EXPECT_NEAR(m1.conflictors, -11.25, 1e-9);
  EXPECT_NEAR(r.behaviours[2].parts.environment, 5.0, 1e-9);
  ASSERT_TRUE(r.selected);
  EXPECT_EQ(*r.selected, 0u);
  EXPECT_EQ(r.reductions, 0);
  EXPECT_DOUBLE_EQ(state.activation[0], 0.0);
  EXPECT_NEAR(state.activation[1], 810.0 / 83.0, 1e-9);
}

// n0: pre {a=p} add {g} del {q}      α = 30
// n1: pre {b=q} add {h} del {p, g}   α = 10
// goal {g, h}; state {p, q, g}: g achieved (protected), h not. π = 20, φ = 10, γ = 20, δ = 10.
//   input from state:  n0: 10/(1·1) = 10;  n1: 10
//   input from goals:  n1 achieves h: 20/(1·1) = 20
//   protected goal g is in n1's delete list: −δ/(#U(g)·#d1) = −10/(1·2) = −5
//   takes away: n0 → n1 via p: α0·(δ/γ)/(#U(p)·#d1) = 30·0.5/2 = 7.5 (≤ α1 = 10)
//               n1 → n0 via q: 10·0.5/1 = 5, but n1 is weaker and n0 conflicts with it via a true
//               proposition (p): mutual conflict, n1 spares n0
//   raw: n0 = 30 + 10 = 40;  n1 = 10 + 10 + 20 − 5 − 7.5 = 27.5;  sum 67.5 → ×40/67.5
//   n0 = 640/27 ≈ 23.70, n1 = 440/27 ≈ 16.30; θ = 45: none passes; one lowering to 40.5,
//   which carries to the next step.
TEST(MaesStep, ProtectedGoalsAndMutualConflict) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "mutual", {make("n0", {P}, {G}, {Q}, 30), make("n1", {Q}, {H}, {P, G}, 10)}, {G, H},
                    maes(20, 10, 20, 10, 45));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p", "q", "g"}), state);
  EXPECT_NEAR(r.behaviours[0].activation, 640.0 / 27.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].activation, 440.0 / 27.0, 1e-9);
  EXPECT_NEAR(r.behaviours[0].parts.conflictors, 0.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].parts.conflictors, -7.5, 1e-9);
  EXPECT_NEAR(r.behaviours[1].parts.protection, -5.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].parts.goal, 20.0, 1e-9);
  EXPECT_FALSE(r.selected);
  EXPECT_EQ(r.reductions, 1);
  EXPECT_NEAR(state.threshold, 40.5, 1e-9);
}

// Inhibition never takes more than the inhibited behaviour has, and activations stay ≥ 0.
// k0: pre {p} add {g} α = 100; k1: pre {r} add {g} del {p} α = 1. State {p}: k0 → k1 via p would
// take 100·(δ/γ)/(1·1) = 100 but is capped at α1 = 1.
//   raw: k0 = 100 + φ/(1·1) = 100 + 10 = 110 (g: γ/(#A(g)·1) = 10 more → 120);
//        k1 = 1 + 10 (goal) − 1 = 10;  sum 130 → ×(2·10)/130
TEST(MaesStep, InhibitionIsCappedByTheInhibitedActivation) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "cap", {make("k0", {P}, {G}, {}, 100), make("k1", {R}, {G}, {P}, 1)}, {G},
                    maes(10, 10, 20, 20, 1));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p"}), state);
  EXPECT_NEAR(r.behaviours[1].parts.conflictors, -1.0, 1e-9);
  EXPECT_NEAR(r.behaviours[0].activation, 120.0 * 20.0 / 130.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].activation, 10.0 * 20.0 / 130.0, 1e-9);
}

// The shipped modules under Maes: after every step go-to-room's and navigate's mean activation
// is π (20); avoid-obstacles, with no obstacle, has no input at all and stays at 0 (nothing to
// scale). With θ = 45 and one 10 % lowering per step the go-to-room module, facing a door it
// sees, selects centre-door once θ has come down far enough.
TEST(MaesStep, ShippedModulesKeepTheirMeanAtPi) {
  ModuleSet set = load_module_set(test::networks_dir() / "paper.yaml", Variant::Maes);
  set.set_domain("rooms", {"1", "2", "3", "4"});  // the built-in office's rooms
  set.activate("go-to-room", {{"room", "2"}});
  const auto truth = set.vocabulary().propositions.table({"in-corridor", "door-seen"});
  const std::size_t go = *set.find("go-to-room");
  int steps = 0;
  for (; steps < 50 && !set.report(go).selected; ++steps) {
    set.step(truth);
    for (const char* name : {"go-to-room", "navigate"}) {
      const auto& bs = set.report(*set.find(name)).behaviours;
      const double mean = std::accumulate(bs.begin(), bs.end(), 0.0,
                                          [](double a, const BehaviourReport& b) { return a + b.activation; }) /
                          static_cast<double>(bs.size());
      EXPECT_NEAR(mean, 20.0, 1e-9) << name;
    }
    for (const BehaviourReport& b : set.report(*set.find("avoid-obstacles")).behaviours) EXPECT_EQ(b.activation, 0.0);
  }
  ASSERT_TRUE(set.report(go).selected);
  EXPECT_EQ(set.module(go).network.behaviour(*set.report(go).selected).name, "centre-door");
  EXPECT_GT(steps, 1);  // θ = 45 is above any go-to-room activation at first
}

}  // namespace
}  // namespace officebot::behaviour
