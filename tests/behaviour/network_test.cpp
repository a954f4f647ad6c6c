// Tests of engine/behaviour/src/network.cpp: link derivation, Eq. (1)-(2) against numbers worked
// by hand, selection with a lowering threshold, and the report's parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "officebot/behaviour/network.hpp"
#include "officebot/core/rng.hpp"

namespace officebot::behaviour {
namespace {

constexpr PropositionId P = 0, Q = 1, R = 2, S = 3, G = 4;

// prefix + k, appended rather than with operator+ (which trips GCC 12's -Wrestrict at -O3).
std::string numbered(const char* prefix, int k) {
  std::string s(prefix);
  s.append(std::to_string(k));
  return s;
}

Behaviour make(std::string name, PropositionList pre, PropositionList add, PropositionList del) {
  Behaviour b;
  b.name = std::move(name);
  b.preconditions = std::move(pre);
  b.add_list = std::move(add);
  b.delete_list = std::move(del);
  b.action.primitive = 1;  // idle, no parameters
  return b;
}

// The hand-worked network of these tests (goal {g}):
//   b0: pre {p}    add {q}  del {}
//   b1: pre {q}    add {r}  del {p}
//   b2: pre {r}    add {g}  del {q}
//   b3: pre {p, s} add {g}  del {r}
std::vector<Behaviour> four() {
  return {make("b0", {P}, {Q}, {}), make("b1", {Q}, {R}, {P}), make("b2", {R}, {G}, {Q}), make("b3", {P, S}, {G}, {R})};
}

NetworkParams weights(int rounds) {
  NetworkParams np;
  np.paper = PaperParams{1.0, 2.0, 0.5, 0.25, 0.2, rounds, 0.0, true};
  return np;
}

TEST(NetworkLinks, DerivedFromTheListsExactly) {
  const Network net(test::tiny_vocabulary(), "four", four(), {G});
  // successor i→j: add_i ∩ pre_j
  const std::vector<SuccessorLink> successors{{0, 1, {Q}}, {1, 2, {R}}};
  // predecessor i→j: pre_i ∩ add_j (the reverse of each successor link)
  const std::vector<PredecessorLink> predecessors{{1, 0, {Q}}, {2, 1, {R}}};
  // conflictor i→j: pre_i ∩ del_j
  const std::vector<ConflictorLink> conflictors{{0, 1, {P}}, {1, 2, {Q}}, {2, 3, {R}}, {3, 1, {P}}};
  EXPECT_EQ(std::vector(net.successor_links().begin(), net.successor_links().end()), successors);
  EXPECT_EQ(std::vector(net.predecessor_links().begin(), net.predecessor_links().end()), predecessors);
  EXPECT_EQ(std::vector(net.conflictor_links().begin(), net.conflictor_links().end()), conflictors);
  // Per-behaviour adjacency: the links leaving each behaviour.
  ASSERT_EQ(net.conflictors(3).size(), 1u);
  EXPECT_EQ(net.conflictors(3)[0].to, 1u);
  EXPECT_TRUE(net.successors(3).empty());
  EXPECT_EQ(net.predecessors(2).size(), 1u);
}

TEST(NetworkLinks, SharedPropositionsGroupIntoOneLinkAndNoSelfLinks) {
  // a: pre {p, q} del {p}; b: add {q, p}. One link b→a through both, in a's list order for the
  // predecessor link; a's own delete of its precondition p is no link.
  const Network net(test::tiny_vocabulary(), "pair", {make("a", {P, Q}, {G}, {P}), make("b", {}, {Q, P}, {})}, {G});
  const std::vector<SuccessorLink> successors{{1, 0, {Q, P}}};
  const std::vector<PredecessorLink> predecessors{{0, 1, {P, Q}}};
  EXPECT_EQ(std::vector(net.successor_links().begin(), net.successor_links().end()), successors);
  EXPECT_EQ(std::vector(net.predecessor_links().begin(), net.predecessor_links().end()), predecessors);
  EXPECT_TRUE(net.conflictor_links().empty());
}

TEST(NetworkLinks, SparseChainOfAThousandHasOneLinkPerStep) {
  // A chain b_k: pre {x_k} add {x_{k+1}} over a vocabulary of 1,001 propositions: 999 successor
  // links, not n² entries.
  auto vocab = std::make_shared<Vocabulary>();
  for (int k = 0; k <= 1000; ++k) vocab->propositions.add(Proposition{numbered("x", k), "", "", {}, {}});
  vocab->primitives.add(Primitive{"idle", "", {}});
  std::vector<Behaviour> chain;
  for (PropositionId k = 0; k < 1000; ++k) {
    Behaviour b = make(numbered("b", k), {k}, {static_cast<PropositionId>(k + 1)}, {});
    b.action.primitive = 0;
    chain.push_back(std::move(b));
  }
  const Network net(vocab, "chain", std::move(chain), {1000});
  EXPECT_EQ(net.successor_links().size(), 999u);
  EXPECT_EQ(net.predecessor_links().size(), 999u);
  EXPECT_TRUE(net.conflictor_links().empty());
  EXPECT_EQ(net.successors(500)[0].to, 501u);
}

// State {p, s} (q, r, g false); w_e = 1, w_g = 2, w_p = 0.5, w_s = 0.25, w_c = 0.2, one round.
// Executable: b0 (p) and b3 (p, s).
// Eq. (1):  b0: E = 1 (p)            → 1
//           b1: q false              → 0
//           b2: r false, G = 1 (g)   → 2
//           b3: E = 2 (p, s), G = 1  → 2 + 2 = 4
// Eq. (2), every term from the Eq. (1) values, links open as the state says:
//   b0: P from b1 (via q, false): 0.5·0 = 0                                  → 1
//   b1: P from b2 (via r, false): 0.5·2 = 1; S from b0 (executable, via q false): 0.25·1 = 0.25;
//       C: b0→b1 and b3→b1 via p (true): −0.2·(1 + 4) = −1                   → 0.25
//   b2: S from b1: not executable; C b1→b2 via q (false): closed             → 2
//   b3: C b2→b3 via r (false): closed                                        → 4
// Selection: executable b0 (1), b3 (4); θ = 1 → b3 with no lowering.
TEST(NetworkStep, EquationsOneAndTwoMatchTheHandWorkedValues) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "four", four(), {G}, weights(1));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p", "s"}), state);
  const double expected[] = {1.0, 0.25, 2.0, 4.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.behaviours[i].activation, expected[i], 1e-9) << "b" << i;
  const ActivationParts& b1 = r.behaviours[1].parts;
  EXPECT_NEAR(b1.environment, 0.0, 1e-9);
  EXPECT_NEAR(b1.goal, 0.0, 1e-9);
  EXPECT_NEAR(b1.predecessors, 1.0, 1e-9);
  EXPECT_NEAR(b1.successors, 0.25, 1e-9);
  EXPECT_NEAR(b1.conflictors, -1.0, 1e-9);
  EXPECT_NEAR(r.behaviours[3].parts.environment, 2.0, 1e-9);
  EXPECT_NEAR(r.behaviours[3].parts.goal, 2.0, 1e-9);
  EXPECT_TRUE(r.behaviours[0].executable);
  EXPECT_FALSE(r.behaviours[1].executable);
  ASSERT_TRUE(r.selected);
  EXPECT_EQ(*r.selected, 3u);
  EXPECT_EQ(r.reductions, 0);
  EXPECT_DOUBLE_EQ(r.threshold, 1.0);
}

// Two rounds, synchronous: round 2 reads round 1's values [1, 0.25, 2, 4].
//   b0: 1 + 0.5·0.25 (P from b1)                                   = 1.125
//   b1: 0.25 + 0.5·2 (P from b2) + 0.25·1 (S from b0) − 0.2·(1 + 4) = 0.5
//   b2, b3 unchanged: 2, 4.
// b1's parts over both rounds: P = 1 + 1 = 2, S = 0.25 + 0.25 = 0.5, C = −1 − 1 = −2.
TEST(NetworkStep, RoundsAreSynchronousAndPartsAccumulate) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "four", four(), {G}, weights(2));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p", "s"}), state);
  const double expected[] = {1.125, 0.5, 2.0, 4.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.behaviours[i].activation, expected[i], 1e-9) << "b" << i;
  EXPECT_NEAR(r.behaviours[1].parts.predecessors, 2.0, 1e-9);
  EXPECT_NEAR(r.behaviours[1].parts.successors, 0.5, 1e-9);
  EXPECT_NEAR(r.behaviours[1].parts.conflictors, -2.0, 1e-9);
  EXPECT_NEAR(r.behaviours[0].parts.predecessors, 0.125, 1e-9);
}

// gate_by_state off: every link counts whatever the state (S still only from executable ones).
// Differences from the gated step: b2 is inhibited by b1 via q: −0.2·0 = 0; b3 by b2 via r:
// −0.2·2 = −0.4 → 3.6. The others as before: [1, 0.25, 2, 3.6].
TEST(NetworkStep, UngatedLinksAlwaysCarryEnergy) {
  const auto vocab = test::tiny_vocabulary();
  NetworkParams np = weights(1);
  np.paper.gate_by_state = false;
  const Network net(vocab, "four", four(), {G}, np);
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p", "s"}), state);
  const double expected[] = {1.0, 0.25, 2.0, 3.6};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.behaviours[i].activation, expected[i], 1e-9) << "b" << i;
}

// carry_over 0.5, same state twice. Step 1 as above: [1, 0.25, 2, 4].
// Step 2 starts from Eq. (1) + 0.5·[1, 0.25, 2, 4] = [1.5, 0.125, 3, 6]:
//   b0: 1.5 + 0.5·0.125                              = 1.5625
//   b1: 0.125 + 0.5·3 + 0.25·1.5 − 0.2·(1.5 + 6)      = 0.5
//   b2: 3, b3: 6.
TEST(NetworkStep, CarryOverKeepsAFractionOfTheLastStep) {
  const auto vocab = test::tiny_vocabulary();
  NetworkParams np = weights(1);
  np.paper.carry_over = 0.5;
  const Network net(vocab, "four", four(), {G}, np);
  NetworkState state = net.make_state();
  const auto truth = vocab->propositions.table({"p", "s"});
  net.step(truth, state);
  const StepReport& r = net.step(truth, state);
  const double expected[] = {1.5625, 0.5, 3.0, 6.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.behaviours[i].activation, expected[i], 1e-9) << "b" << i;
  EXPECT_NEAR(r.behaviours[3].parts.carried, 2.0, 1e-9);
}

// θ = 10, lowered by half: the best executable (b3, 4) passes after 10 → 5 → 2.5, two
// reductions; θ is back at 10 for the next step.
TEST(NetworkSelection, LowersTheThresholdUntilTheBestExecutablePasses) {
  const auto vocab = test::tiny_vocabulary();
  NetworkParams np = weights(1);
  np.selection = SelectionParams{10.0, 0.5, 100};
  const Network net(vocab, "four", four(), {G}, np);
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p", "s"}), state);
  ASSERT_TRUE(r.selected);
  EXPECT_EQ(*r.selected, 3u);
  EXPECT_EQ(r.reductions, 2);
  EXPECT_DOUBLE_EQ(r.threshold, 2.5);
  EXPECT_DOUBLE_EQ(state.threshold, 10.0);
}

// At most one lowering per step: step 1 lowers 10 → 5 and selects nothing, θ stays at 5; step
// 2 lowers 5 → 2.5 and selects b3 after one reduction; θ resets to 10.
TEST(NetworkSelection, BoundedLoweringCarriesTheLoweredThresholdToTheNextStep) {
  const auto vocab = test::tiny_vocabulary();
  NetworkParams np = weights(1);
  np.selection = SelectionParams{10.0, 0.5, 1};
  const Network net(vocab, "four", four(), {G}, np);
  NetworkState state = net.make_state();
  const auto truth = vocab->propositions.table({"p", "s"});
  const StepReport& r = net.step(truth, state);
  EXPECT_FALSE(r.selected);
  EXPECT_EQ(r.reductions, 1);
  EXPECT_DOUBLE_EQ(state.threshold, 5.0);
  net.step(truth, state);
  ASSERT_TRUE(r.selected);
  EXPECT_EQ(*r.selected, 3u);
  EXPECT_EQ(r.reductions, 1);
  EXPECT_DOUBLE_EQ(r.threshold, 2.5);
  EXPECT_DOUBLE_EQ(state.threshold, 10.0);
}

// State {p} only: b3 (3) and b2 (2) have the most activation but are not executable; b0 (1) is.
//   Eq. (1): [1, 0, 2, 1 + 2 = 3]; b1 gets 0.5·2 + 0.25·1 − 0.2·(1 + 3) = 0.45.
TEST(NetworkSelection, NeverSelectsANonExecutableBehaviour) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "four", four(), {G}, weights(1));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"p"}), state);
  const double expected[] = {1.0, 0.45, 2.0, 3.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.behaviours[i].activation, expected[i], 1e-9) << "b" << i;
  ASSERT_TRUE(r.selected);
  EXPECT_EQ(*r.selected, 0u);
}

TEST(NetworkSelection, NothingExecutableSelectsNothingAndKeepsTheThreshold) {
  const auto vocab = test::tiny_vocabulary();
  const Network net(vocab, "four", four(), {G}, weights(1));
  NetworkState state = net.make_state();
  const StepReport& r = net.step(vocab->propositions.table({"s"}), state);
  EXPECT_FALSE(r.selected);
  EXPECT_EQ(r.reductions, 0);
  EXPECT_DOUBLE_EQ(state.threshold, 1.0);
}

TEST(NetworkSelection, TiesGoToTheBehaviourDeclaredFirst) {
  const auto vocab = test::tiny_vocabulary();
  // Two behaviours with the same lists: equal activations (1 + 2 = 3 each).
  const Network ab(vocab, "ab", {make("a", {P}, {G}, {}), make("b", {P}, {G}, {})}, {G}, weights(1));
  const Network ba(vocab, "ba", {make("b", {P}, {G}, {}), make("a", {P}, {G}, {})}, {G}, weights(1));
  NetworkState sa = ab.make_state(), sb = ba.make_state();
  const auto truth = vocab->propositions.table({"p"});
  const StepReport& ra = ab.step(truth, sa);
  const StepReport& rb = ba.step(truth, sb);
  EXPECT_NEAR(ra.behaviours[0].activation, 3.0, 1e-9);
  EXPECT_NEAR(ra.behaviours[1].activation, 3.0, 1e-9);
  EXPECT_EQ(ab.behaviour(*ra.selected).name, "a");
  EXPECT_EQ(ba.behaviour(*rb.selected).name, "b");
}

// A reference of the paper's variant written from docs/model.md alone, dense and slow: Eq. (1),
// then R synchronous rounds of Eq. (2) with the link indicators tested pair by pair from the
// lists, never from Network's derived links. `last` is A(t−1); returns each behaviour's parts.
bool holds(const PropositionList& list, PropositionId p) { return std::find(list.begin(), list.end(), p) != list.end(); }

std::vector<ActivationParts> reference_step(const std::vector<Behaviour>& bs, const Goal& goal, const PaperParams& w,
                                            const PropositionTable& truth, const std::vector<double>& last) {
  const std::size_t n = bs.size();
  const auto executable = [&](std::size_t j) {
    return std::all_of(bs[j].preconditions.begin(), bs[j].preconditions.end(), [&](PropositionId p) { return truth[p]; });
  };
  // Does some p of `a` ∩ `b` make the link count now (gate: `wanted` is the truth it needs)?
  const auto link = [&](const PropositionList& a, const PropositionList& b, bool wanted) {
    for (PropositionId p : a) {
      if (holds(b, p) && (!w.gate_by_state || truth[p] == wanted)) return true;
    }
    return false;
  };
  std::vector<ActivationParts> parts(n);
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    double e = 0, g = 0;
    for (PropositionId p : bs[i].preconditions) e += truth[p] ? 1 : 0;          // E_{i,n}
    for (PropositionId m : goal) g += !truth[m] && holds(bs[i].add_list, m) ? 1 : 0;  // G_{i,m}
    parts[i].carried = w.carry_over * last[i];
    parts[i].environment = w.environment * e;
    parts[i].goal = w.goal * g;
    a[i] = parts[i].carried + parts[i].environment + parts[i].goal;
  }
  for (int r = 0; r < w.rounds; ++r) {
    std::vector<double> next(n);
    for (std::size_t i = 0; i < n; ++i) {
      double p = 0, sc = 0, c = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        if (link(bs[i].add_list, bs[j].preconditions, false)) p += a[j];                   // P: add_i ∩ pre_j, false
        if (executable(j) && link(bs[i].preconditions, bs[j].add_list, false)) sc += a[j];  // S: pre_i ∩ add_j, false
        if (link(bs[j].preconditions, bs[i].delete_list, true)) c += a[j];                 // C: pre_j ∩ del_i, true
      }
      parts[i].predecessors += w.predecessor * p;
      parts[i].successors += w.successor * sc;
      parts[i].conflictors -= w.conflictor * c;
      next[i] = a[i] + w.predecessor * p + w.successor * sc - w.conflictor * c;
    }
    a = next;
  }
  return parts;
}

// The reference itself against the hand-worked two-round step above: [1.125, 0.5, 2, 4].
TEST(NetworkReport, TheReferenceMatchesTheHandWorkedValues) {
  const auto vocab = test::tiny_vocabulary();
  const auto parts = reference_step(four(), {G}, weights(2).paper, vocab->propositions.table({"p", "s"}), {0, 0, 0, 0});
  const double expected[] = {1.125, 0.5, 2.0, 4.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(parts[i].total(), expected[i], 1e-12) << "b" << i;
  EXPECT_NEAR(parts[1].conflictors, -2.0, 1e-12);
}

// Each behaviour's activation and every part of it, against the reference, for a random network
// of 60 behaviours over 40 propositions and 20 random states in turn, with carry-over 0.5, three
// rounds and distinct weights (a swapped weight or link kind shows), gated and ungated. The
// exchange weights are small so that activations stay moderate over the 20 steps (at most about
// 70 gated, 3,600 ungated); the tolerance is relative to each value.
TEST(NetworkReport, EveryActivationAndPartMatchesAReferenceOfEquationsOneAndTwo) {
  auto vocab = std::make_shared<Vocabulary>();
  for (int k = 0; k < 40; ++k) vocab->propositions.add(Proposition{numbered("x", k), "", "", {}, {}});
  vocab->primitives.add(Primitive{"idle", "", {}});
  Rng rng(20120101);
  const auto pick = [&](int count) {
    PropositionList list;
    while (static_cast<int>(list.size()) < count) {
      const auto p = static_cast<PropositionId>(rng.next() % 40);
      if (std::find(list.begin(), list.end(), p) == list.end()) list.push_back(p);
    }
    return list;
  };
  std::vector<Behaviour> bs;
  for (int i = 0; i < 60; ++i) {
    Behaviour b = make(numbered("b", i), pick(1 + static_cast<int>(rng.next() % 3)),
                       pick(1 + static_cast<int>(rng.next() % 3)), pick(static_cast<int>(rng.next() % 3)));
    b.action.primitive = 0;
    bs.push_back(std::move(b));
  }
  const Goal goal{bs[0].add_list.front(), bs[1].add_list.front()};
  for (bool gate : {true, false}) {
    SCOPED_TRACE(gate ? "gated" : "ungated");
    NetworkParams np;
    np.paper = PaperParams{1.0, 2.0, 0.1, 0.05, 0.08, 3, 0.5, gate};
    const Network net(vocab, "random", bs, goal, np);
    NetworkState state = net.make_state();
    const void* buffer = state.report.behaviours.data();
    std::vector<double> last(bs.size(), 0.0);
    PropositionTable truth(40);
    int compared = 0, with_p = 0, with_s = 0, with_c = 0;
    for (int step = 0; step < 20; ++step) {
      for (PropositionId p = 0; p < 40; ++p) truth.set(p, rng.uniform() < 0.5);
      const auto want = reference_step(bs, net.goal(), np.paper, truth, last);
      const StepReport& r = net.step(truth, state);
      for (std::size_t i = 0; i < bs.size(); ++i) {
        const ActivationParts& got = r.behaviours[i].parts;
        const double tol = 1e-9 * std::max(1.0, std::abs(want[i].total()));
        ASSERT_NEAR(r.behaviours[i].activation, want[i].total(), tol) << "step " << step << " b" << i;
        EXPECT_NEAR(got.carried, want[i].carried, tol);
        EXPECT_NEAR(got.environment, want[i].environment, tol);
        EXPECT_NEAR(got.goal, want[i].goal, tol);
        EXPECT_NEAR(got.predecessors, want[i].predecessors, tol);
        EXPECT_NEAR(got.successors, want[i].successors, tol);
        EXPECT_NEAR(got.conflictors, want[i].conflictors, tol);
        EXPECT_EQ(got.protection, 0.0);
        EXPECT_EQ(got.normalisation, 0.0);
        last[i] = want[i].total();
        ++compared;
        with_p += want[i].predecessors != 0;
        with_s += want[i].successors != 0;
        with_c += want[i].conflictors != 0;
      }
    }
    EXPECT_EQ(compared, 20 * 60);
    // Every kind of exchange carried energy in many of the 1,200 comparisons (none is vacuous).
    EXPECT_GT(with_p, 100);
    EXPECT_GT(with_s, 100);
    EXPECT_GT(with_c, 100);
    // The report is written in place: the buffers of the first step serve every step.
    EXPECT_EQ(static_cast<const void*>(state.report.behaviours.data()), buffer);
  }
}

TEST(NetworkModel, RejectsAGoalNoBehaviourAchieves) {
  EXPECT_THROW(Network(test::tiny_vocabulary(), "bad", {make("a", {P}, {Q}, {})}, {G}), std::invalid_argument);
}

}  // namespace
}  // namespace officebot::behaviour
