// (:immediate t) where tasks run beside each other: CHIMP may place another task's steps
// before t, which SHOP2 does next, so the translation reports it; where nothing can come
// between (an ordered network, or t first after a reduction that reads no state), it does not.
#include <gtest/gtest.h>

#include <string>

#include "tests/translators/translation_harness.hpp"

using namespace sc;

namespace {

// `fetch` reads the state, then does !pick next; `go` reads nothing before !move.
const char* kErrands = R"(
(defdomain errands (
  (:operator (!pick ?x) ((at ?x)) ((at ?x)) ((held ?x)))
  (:operator (!move ?x) () () ((moved ?x)))
  (:method (fetch ?x) ((at ?x)) ((:task :immediate !pick ?x)))
  (:method (go ?x) () ((:task :immediate !move ?x)))))
(defproblem beside errands ((at a) (at b)) (:unordered (fetch a) (go b)))
(defproblem one-after-another errands ((at a) (at b)) ((fetch a) (go b)))
)";

size_t immediate_warnings(const sc::testing::Translated& t) {
  size_t n = 0;
  for (const std::string& w : t.result.warnings) n += w.find("is :immediate but runs beside") != std::string::npos;
  return n;
}

TEST(TranslateImmediateTasks, ReportedOnlyWhereOtherStepsMayComeBetween) {
  sc::testing::Translated beside;
  sc::testing::translate_text(beside, "errands", kErrands, "BESIDE");
  EXPECT_FALSE(beside.result.report.exact()) << beside.result.summary;
  EXPECT_EQ(immediate_warnings(beside), 1u) << beside.result.summary;  // !pick; !move follows a reduction reading nothing
  bool at_pick = false;
  for (const std::string& w : beside.result.warnings) at_pick |= w.find("(!PICK ?X) is :immediate") != std::string::npos;
  EXPECT_TRUE(at_pick) << beside.result.summary;

  sc::testing::Translated ordered;
  sc::testing::translate_text(ordered, "errands", kErrands, "ONE-AFTER-ANOTHER");
  EXPECT_TRUE(ordered.result.report.exact()) << ordered.result.summary;
  EXPECT_EQ(immediate_warnings(ordered), 0u);
  sc::testing::expect_shop2s_first_plan(ordered);
}

}  // namespace
