// One compiled domain shared by two planners: planning writes nothing into it (the problem's
// task templates, terms and forms and the prover's temporary terms live in each search's own
// arrays), so interleaved plans on two planners equal the plans of planners of their own.
#include <gtest/gtest.h>

#include "lisp/printer.hpp"
#include "shop/engine/compiled.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

// Job's note is a form here, so the domain has forms and each problem adds its own.
const std::string kText = guarded_jobs("(call + ?n 0)");

// What planning could change in a compiled domain, printed: every term, task template and
// form (the arrays a search continues), and the sizes of the others.
std::string contents(const engine::CompiledDomain& d) {
  std::string s;
  for (const engine::Term& t : d.terms) {
    s += std::to_string(t.kind) + "/" + std::to_string(t.slot) + "/" + std::to_string(t.first) + "/" +
         std::to_string(t.count) + (t.dotted ? "." : "") + lisp::print(t.value) + " ";
  }
  s += "|";
  for (const engine::TaskTemplate& t : d.task_templates) {
    s += std::to_string(t.kind) + "/" + std::to_string(t.name) + (t.immediate ? "!" : "") + "/" +
         std::to_string(t.args.first) + "+" + std::to_string(t.args.count) + "(";
    for (uint32_t c : t.children) s += std::to_string(c) + ",";
    for (int32_t f : t.arg_forms) s += "f" + std::to_string(f) + ",";
    s += ") ";
  }
  s += "|";
  for (const engine::FormInfo& f : d.forms) {
    for (const auto& [slot, name] : f.slots) s += std::to_string(slot) + lisp::print(name) + ",";
    s += std::to_string(f.width) + " ";
  }
  s += "|" + std::to_string(d.goals.size()) + " " + std::to_string(d.seqs.size()) + " " +
       std::to_string(d.effects.size()) + " " + std::to_string(d.operators.size()) + " " +
       std::to_string(d.methods.size()) + " " + std::to_string(d.axioms.size());
  return s;
}

TEST(SharedDomain, TwoPlannersInterleavedPlanAsPlannersOfTheirOwn) {
  const Loaded l = load(kText);
  const Problem& p1 = l.problems.at(0);
  const Problem& p2 = l.problems.at(1);
  TinyEvaluator ev;
  std::string alone1, alone2;
  {
    Planner own1(l.domain, ev), own2(l.domain, ev);
    alone1 = first_plan_and_tree(own1, p1);
    alone2 = first_plan_and_tree(own2, p2);
  }
  // Hand-checked: (!cover a a) would break the protection of a, so a goes onto b; p2 puts b
  // on c first (the state's order; b itself is refused by the protection), then on d (c is
  // no longer clear), protecting b twice.
  EXPECT_EQ(alone1.rfind("(!GUARD A) (!COVER A B) (!NOTE 3) ", 0), 0u) << alone1;
  const bool c_first = alone2.rfind("(!GUARD B) (!COVER B C) (!NOTE 7) (!GUARD B) (!COVER B D) (!NOTE 8) ", 0) == 0;
  const bool d_first = alone2.rfind("(!GUARD B) (!COVER B D) (!NOTE 7) (!GUARD B) (!COVER B C) (!NOTE 8) ", 0) == 0;
  EXPECT_TRUE(c_first && !d_first) << alone2;

  const std::shared_ptr<const engine::CompiledDomain> shared = Planner::compile(l.domain, ev);
  const std::string before = contents(*shared);
  // The printout shows the domain's terms and its form.
  ASSERT_NE(before.find("?X"), std::string::npos) << before;
  ASSERT_NE(before.find("?N,"), std::string::npos) << before;
  Planner a(shared, ev), b(shared, ev);
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(first_plan_and_tree(a, p1), alone1) << "round " << round;
    EXPECT_EQ(first_plan_and_tree(b, p2), alone2) << "round " << round;
    EXPECT_EQ(first_plan_and_tree(b, p1), alone1) << "round " << round;
    EXPECT_EQ(first_plan_and_tree(a, p2), alone2) << "round " << round;
  }
  EXPECT_EQ(contents(*shared), before);
}

}  // namespace
}  // namespace sc::shop::testing
