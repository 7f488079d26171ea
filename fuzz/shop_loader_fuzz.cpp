// libFuzzer target: the Lisp reader, the SHOP loader (top-level forms run in the
// interpreter) and a short search of every problem the input defines. Anything but an
// sc::Error or a LimitReached escaping is a finding; so is a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lisp/interpreter.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/checks.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Small limits: a looping input must end the run quickly, not time the fuzzer out.
  const sc::SearchLimits limits{0.2, 2000, 1500};
  try {
    sc::lisp::Interpreter interpreter;
    sc::shop::Loader loader(&interpreter);
    const sc::LimitGuard guard(limits);
    interpreter.set_poll([&guard] { guard.check_clock_and_memory(); });
    loader.load_text("fuzz.lisp", text);
    interpreter.set_poll(nullptr);
    for (const auto& problem : loader.problems()) {
      const sc::shop::Domain& domain = loader.domain_for(problem, 0);
      sc::shop::check_domain(domain);
      sc::shop::check_problem(domain, problem);
      sc::shop::Planner planner(domain, interpreter);
      sc::shop::PlanOptions options;
      options.limits = limits;
      options.record_tree = true;
      (void)planner.plan(problem, options);
    }
  } catch (const sc::Error&) {
  } catch (const sc::LimitReached&) {
  }
  return 0;
}
