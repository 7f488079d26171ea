// Randomised soundness of the exact fragment: small generated SHOP2 delivery domains with
// static roads, blocked places, a one-object hand (a negated fluent) and an if-then-else
// goto method. For each: the translation is exact, CHIMP finds a plan exactly when SHOP2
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
  (:operator (!drop ?o ?l) ((at ?l) (holding ?o)) ((holding ?o)) ((on ?o ?l)))
  (:method (goto ?to)
    here ((at ?to)) ()
    one ((at ?x) (road ?x ?to)) ((!move ?x ?to))
    two ((at ?x) (road ?x ?y) (road ?y ?to)) ((!move ?x ?y) (!move ?y ?to)))
  (:method (deliver ?o ?to) ((on ?o ?l)) ((goto ?l) (!pick ?o ?l) (goto ?to) (!drop ?o ?to)))
  (:method (deliver ?o ?to) ((holding ?o)) ((goto ?to) (!drop ?o ?to)))))
)";

std::string problem(std::mt19937& rng) {
  std::uniform_int_distribution<int> coin(0, 99);
  int places = 3 + coin(rng) % 2;
  std::string atoms;
  for (int a = 0; a < places; ++a)
    for (int b = 0; b < places; ++b)
      if (a != b && coin(rng) < 45) atoms += fmt::format(" (road l{} l{})", a, b);
  for (int a = 0; a < places; ++a)
    if (coin(rng) < 15) atoms += fmt::format(" (blocked l{})", a);
  atoms += fmt::format(" (at l{})", coin(rng) % places);
  atoms += fmt::format(" (on o1 l{})", coin(rng) % places);
  if (coin(rng) < 50) atoms += " (holding o2)";
  else atoms += fmt::format(" (on o2 l{})", coin(rng) % places);
  std::string tasks = fmt::format("(deliver o1 l{})", coin(rng) % places);
  if (coin(rng) < 60) tasks += fmt::format(" (deliver o2 l{})", coin(rng) % places);
  return fmt::format("(defproblem p delivery ({}) (:ordered {}))", atoms, tasks);
}

TEST(TranslateSoundness, GeneratedDomainsPlanAlikeInShopAndChimp) {
  std::mt19937 rng(20260517);
  int with_plan = 0, without_plan = 0;
  for (int round = 0; round < 30; ++round) {
    std::string text = std::string(kDomain) + problem(rng);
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

}  // namespace
