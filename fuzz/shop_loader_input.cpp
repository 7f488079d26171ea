#include <memory>
#include <string>

#include "fuzz/fresh_interpreter.hpp"
#include "fuzz/input_scope.hpp"
#include "fuzz/inputs.hpp"
#include "lisp/interpreter.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/checks.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

namespace sc::fuzz {

void shop_loader_input(std::string_view text) {
  const InputScope scope;
  // Small limits: a looping input must end the run quickly, not time the fuzzer out.
  const SearchLimits limits{0.05, 500, 1500};
  try {
    const std::unique_ptr<lisp::Interpreter> fresh = fresh_interpreter();
    lisp::Interpreter& interpreter = *fresh;
    shop::Loader loader(&interpreter);
    const LimitGuard guard(limits);
    interpreter.set_poll([&guard] { guard.check_clock_and_memory(); });
    loader.load_text("fuzz.lisp", std::string(text));
    interpreter.set_poll(nullptr);
    for (const auto& problem : loader.problems()) {
      const shop::Domain& domain = loader.domain_for(problem, 0);
      shop::check_domain(domain);
      shop::check_problem(domain, problem);
      shop::Planner planner(domain, interpreter);
      shop::PlanOptions options;
      options.limits = limits;
      options.record_tree = true;
      (void)planner.plan(problem, options);
    }
  } catch (const Error&) {
  } catch (const LimitReached&) {
  }
}

}  // namespace sc::fuzz
