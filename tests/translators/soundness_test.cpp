// Randomised soundness of the exact fragment: small generated SHOP2 delivery domains with
// static roads, blocked places, a one-object hand (a negated fluent), an if-then-else
// goto method, and litter that a forall effect sweeps (several pieces at one place). For each: the translation is exact, CHIMP finds a plan exactly when SHOP2
// does, and every CHIMP plan replays in SHOP2.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <random>

#include "tests/translators/translation_harness.hpp"

namespace {

const char* kDomain = R"(
(defdomain delivery (
  (:operator (!move ?from ?to) ((at ?from) (road ?from ?to) (not (blocked ?to))) ((at ?from)) ((at ?to)))
  (:operator (!pick ?o ?l) ((at ?l) (on ?o ?l) (not (holding ?any))) ((on ?o ?l)) ((holding ?o)))
  (:operator (!drop ?o ?l) ((at ?l) (holding ?o) (not (litter ?any ?l))) ((holding ?o)) ((on ?o ?l)))
  (:operator (!sweep ?l) ((at ?l)) ((forall (?x) ((litter ?x ?l)) ((litter ?x ?l)))) ())
  (:method (goto ?to)
    here ((at ?to)) ()
    one ((at ?x) (road ?x ?to)) ((!move ?x ?to))
    two ((at ?x) (road ?x ?y) (road ?y ?to)) ((!move ?x ?y) (!move ?y ?to)))
  (:method (deliver ?o ?to) ((on ?o ?l)) ((goto ?l) (!pick ?o ?l) (goto ?to) (!sweep ?to) (!drop ?o ?to)))
  (:method (deliver ?o ?to) ((holding ?o)) ((goto ?to) (!sweep ?to) (!drop ?o ?to)))))
)";

// The same world with Lisp tests the translation computes: a road longer than 6 is too long
// for !move, and goto's one-road branch compares two places with eq.
const char* kMeasuredDomain = R"(
(defdomain delivery (
  (:operator (!move ?from ?to)
    ((at ?from) (road ?from ?to ?length) (call <= ?length 6) (not (blocked ?to))) ((at ?from)) ((at ?to)))
  (:operator (!pick ?o ?l) ((at ?l) (on ?o ?l) (not (holding ?any))) ((on ?o ?l)) ((holding ?o)))
  (:operator (!drop ?o ?l) ((at ?l) (holding ?o) (not (litter ?any ?l))) ((holding ?o)) ((on ?o ?l)))
  (:operator (!sweep ?l) ((at ?l)) ((forall (?x) ((litter ?x ?l)) ((litter ?x ?l)))) ())
  (:method (goto ?to)
    here ((at ?to)) ()
    one ((at ?x) (road ?x ?to ?n) (eval (not (eq '?x '?to)))) ((!move ?x ?to))
    two ((at ?x) (road ?x ?y ?n) (road ?y ?to ?m)) ((!move ?x ?y) (!move ?y ?to)))
  (:method (deliver ?o ?to) ((on ?o ?l)) ((goto ?l) (!pick ?o ?l) (goto ?to) (!sweep ?to) (!drop ?o ?to)))
  (:method (deliver ?o ?to) ((holding ?o)) ((goto ?to) (!sweep ?to) (!drop ?o ?to)))))
)";

// `lengths`: each road carries a length from 1 to 9 (kMeasuredDomain).
std::string problem(std::mt19937& rng, bool lengths = false) {
  std::uniform_int_distribution<int> coin(0, 99);
  int places = 3 + coin(rng) % 2;
  std::string atoms;
  for (int a = 0; a < places; ++a)
    for (int b = 0; b < places; ++b)
      if (a != b && coin(rng) < (lengths ? 65 : 45))  // with lengths a road may be too long
        atoms += lengths ? fmt::format(" (road l{} l{} {})", a, b, 1 + coin(rng) % 9) : fmt::format(" (road l{} l{})", a, b);
  for (int a = 0; a < places; ++a)
    if (coin(rng) < 15) atoms += fmt::format(" (blocked l{})", a);
  // Litter the sweep's forall must clear all of before a drop: up to three pieces a place.
  for (int w = 0; w < 3; ++w)
    if (coin(rng) < 50) atoms += fmt::format(" (litter w{} l{})", w, coin(rng) % places);
  atoms += fmt::format(" (at l{})", coin(rng) % places);
  atoms += fmt::format(" (on o1 l{})", coin(rng) % places);
  if (coin(rng) < 50) atoms += " (holding o2)";
  else atoms += fmt::format(" (on o2 l{})", coin(rng) % places);
  std::string tasks = fmt::format("(deliver o1 l{})", coin(rng) % places);
  if (coin(rng) < 60) tasks += fmt::format(" (deliver o2 l{})", coin(rng) % places);
  return fmt::format("(defproblem p delivery ({}) (:ordered {}))", atoms, tasks);
}

void expect_alike_on_generated_problems(const char* domain, bool lengths) {
  std::mt19937 rng(20260517);
  int with_plan = 0, without_plan = 0;
  for (int round = 0; round < 60; ++round) {
    std::string text = std::string(domain) + problem(rng, lengths);
    sc::testing::Translated t;
    sc::testing::translate_text(t, fmt::format("delivery{}", round), text);
    ASSERT_TRUE(t.result.report.exact()) << t.result.summary;
    auto shop = sc::testing::shop_plan_length(t);
    auto chimp = sc::testing::chimp_plan(t, 20);
    ASSERT_EQ(shop.has_value(), chimp.has_value()) << text << "\n" << t.result.domain_text;
    if (!chimp) {
      ++without_plan;
      continue;
    }
    ++with_plan;
    EXPECT_EQ(sc::testing::shop_replay(t, *chimp), "") << text;
  }
  // The generator produces both outcomes.
  EXPECT_GT(with_plan, 3);
  EXPECT_GT(without_plan, 0);
}

TEST(TranslateSoundness, GeneratedDomainsPlanAlikeInShopAndChimp) { expect_alike_on_generated_problems(kDomain, false); }

TEST(TranslateSoundness, GeneratedDomainsWithLispTestsPlanAlike) {
  expect_alike_on_generated_problems(kMeasuredDomain, true);
}

// --parallel: two robots work side by side and a door may be closed while they drive, so
// CHIMP runs actions in parallel and every order it leaves open must still replay: a
// read (at, road) must end before a change of it, and a negated read (not blocked, not
// holding) must not overlap the action that makes it true.
const char* kFleetDomain = R"(
(defdomain fleet (
  (:operator (!move ?r ?from ?to) ((at ?r ?from) (road ?from ?to) (not (blocked ?to))) ((at ?r ?from)) ((at ?r ?to)))
  (:operator (!pick ?r ?o ?l) ((at ?r ?l) (on ?o ?l) (not (holding ?r ?any))) ((on ?o ?l)) ((holding ?r ?o)))
  (:operator (!drop ?r ?o ?l) ((at ?r ?l) (holding ?r ?o)) ((holding ?r ?o)) ((on ?o ?l)))
  (:operator (!close ?l) ((not (blocked ?l)) (not (at ?r ?l))) () ((blocked ?l)))
  (:operator (!open ?l) ((blocked ?l)) ((blocked ?l)) ())
  (:method (goto ?r ?to)
    here ((at ?r ?to)) ()
    one ((at ?r ?x) (road ?x ?to)) ((!move ?r ?x ?to))
    two ((at ?r ?x) (road ?x ?y) (road ?y ?to)) ((!move ?r ?x ?y) (!move ?r ?y ?to)))
  (:method (deliver ?r ?o ?to) ((on ?o ?l)) ((goto ?r ?l) (!pick ?r ?o ?l) (goto ?r ?to) (!drop ?r ?o ?to)))
  (:method (close ?l) ((blocked ?l)) () ((not (blocked ?l))) ((!close ?l)))
  (:method (open ?l) ((blocked ?l)) ((!open ?l)) () ())))
)";

std::string fleet_problem(std::mt19937& rng) {
  std::uniform_int_distribution<int> coin(0, 99);
  const int places = 4;
  std::string atoms;
  for (int a = 0; a < places; ++a)
    for (int b = 0; b < places; ++b)
      if (a != b && coin(rng) < 70) atoms += fmt::format(" (road l{} l{})", a, b);
  for (int a = 0; a < places; ++a)
    if (coin(rng) < 20) atoms += fmt::format(" (blocked l{})", a);
  for (int r = 1; r <= 2; ++r) atoms += fmt::format(" (at r{} l{}) (on o{} l{})", r, coin(rng) % places, r, coin(rng) % places);
  std::string tasks;
  for (int k = 0; k < 4; ++k) {
    switch (coin(rng) % 3) {
      case 0: tasks += fmt::format(" (deliver r{} o{} l{})", 1 + coin(rng) % 2, 1 + coin(rng) % 2, coin(rng) % places); break;
      case 1: tasks += fmt::format(" (close l{})", coin(rng) % places); break;
      default: tasks += fmt::format(" (open l{})", coin(rng) % places); break;
    }
  }
  return fmt::format("(defproblem p fleet ({}) (:ordered{}))", atoms, tasks);
}

TEST(TranslateSoundness, ParallelPlansReplayInEveryOrderTheyLeaveOpen) {
  std::mt19937 rng(20261217);
  int with_plan = 0, parallel = 0;
  sc::translators::TranslationOptions options;
  options.parallel = true;
  for (int round = 0; round < 60; ++round) {
    std::string text = std::string(kFleetDomain) + fleet_problem(rng);
    sc::testing::Translated t;
    sc::testing::translate_text(t, fmt::format("fleet{}", round), text, "", options);
    auto shop = sc::testing::shop_plan_length(t);
    auto chimp = sc::testing::chimp_plan(t, 20, true);
    // Planning order is SHOP2's, so a SHOP2 plan's decomposition is open to CHIMP too.
    if (shop) {
      ASSERT_TRUE(chimp.has_value()) << text << "\n" << t.result.domain_text;
    }
    if (!chimp) continue;
    ++with_plan;
    EXPECT_EQ(sc::testing::shop_replay_orders(t, *chimp, 30, static_cast<uint64_t>(round)), "") << text;
    // Count plans that leave some order open (an action pair with no precedence either way).
    const size_t n = chimp->actions.size();
    if (chimp->precedences.size() < n * (n - 1) / 2) ++parallel;
  }
  EXPECT_GT(with_plan, 10);
  EXPECT_GT(parallel, 5);  // the test is about plans that are not totally ordered
}

}  // namespace
