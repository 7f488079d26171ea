#pragma once
// Shared steps of the translator tests: load a SHOP2 text, translate it, plan the
// translation with CHIMP, map the CHIMP plan back and replay it in the SHOP engine.
#include <optional>
#include <string>
#include <vector>

#include "plan/plan.hpp"
#include "lisp/interpreter.hpp"
#include "shop/loader/loader.hpp"
#include "translators/shop_to_chimp.hpp"

namespace sc::testing {

struct Translated {
  lisp::Interpreter interpreter;  // runs the files' top-level forms (the restaurant's world.lisp)
  shop::Loader loader{&interpreter};
  const shop::Problem* problem = nullptr;
  translators::ChimpTranslation result;
  [[nodiscard]] const shop::Domain& domain() const { return loader.domain_for(*problem); }
};

// Loads files (domain first) and translates the problem named `problem` (or the first).
void translate_files(Translated& out, const std::vector<std::string>& files, const std::string& problem,
                     const translators::TranslationOptions& options = {});

// Loads `text` (a domain and problems) and translates the problem named `problem` (or the first).
void translate_text(Translated& out, const std::string& name, const std::string& text, const std::string& problem = "",
                    const translators::TranslationOptions& options = {});

// The CHIMP plan of the translation mapped back to SHOP2 actions (with its precedences when
// asked); nullopt when CHIMP finds none.
std::optional<plan::Plan> chimp_plan(const Translated& t, double time_limit_seconds = 20, bool with_precedences = false);

// Replays a plan's actions in their order in the SHOP engine; "" when it is valid, else why not.
std::string shop_replay(const Translated& t, const plan::Plan& plan);

// Checks that a plan's actions, in their order, are a decomposition of the problem's tasks
// (validate's default check, new objects matched to SHOP's names); "" when they are.
std::string shop_decomposition(const Translated& t, const plan::Plan& plan);

// Replays the earliest-start order and `orders` random linearisations of a partially ordered
// plan; "" when every one is valid, else the first failure and its order.
std::string shop_replay_orders(const Translated& t, const plan::Plan& plan, size_t orders, uint64_t seed);

// SHOP's first plan's length; nullopt when SHOP has no plan.
std::optional<size_t> shop_plan_length(const Translated& t);

// SHOP's first plan, each step printed as SHOP prints it ("(!PICK A)"); nullopt without plan.
std::optional<std::vector<std::string>> shop_first_plan(const Translated& t);

size_t count(const std::string& text, const std::string& what);

// A problem of the table-clearing test domains `tidy`: `objects` objects o1, o2, ... on the
// table's two areas, each an At record named `record_prefix` and its number; the task
// clears the table onto the counter.
std::string tidy_problem(size_t objects, const std::string& record_prefix);

// A CHIMP plan's actions as SHOP prints its steps ("(!PICK A)"), in the plan's order.
std::vector<std::string> steps_of(const plan::Plan& plan);

// Expects CHIMP's plan of the translation to be SHOP2's first plan, step for step, and a
// decomposition of the problem (gtest failures otherwise).
void expect_shop2s_first_plan(const Translated& t);

}  // namespace sc::testing
