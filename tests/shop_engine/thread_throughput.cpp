// shop_thread_throughput PLANS FILES...: plans the problems of FILES (a SHOP domain and its
// problems) PLANS times round robin on one thread, then PLANS times on each of two threads
// sharing one compiled domain, and prints both rates, their ratio and whether every threaded
// plan equals the serial one. It also prints the process CPU time per plan of each phase: on
// a machine that others load too, the wall-time ratio says how many cores were free, while
// equal CPU times per plan say that the threads do not slow each other down. Exit 0 when they
// are equal, 1 when not, 2 for bad input, 77 when a file is absent (ctest's skip).
//
// The domain is compiled once through the loader's interpreter; the serial planner plans
// through that evaluator, each thread through a fork of it (Evaluator::fork) in a heap of its
// own, so domains with Lisp forms (eval, call, assign) qualify as well.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/compiled.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"

namespace {

using namespace sc;

std::string printed(const shop::PlanResult& r) {
  if (r.plans.empty()) return "no plan";
  std::string s;
  for (const shop::PlanStep& step : r.plans[0].steps) s += lisp::print(step.action) + " ";
  return s;
}

// `plans` plans round robin from problem `offset` on; the printed plans per problem index.
std::vector<std::string> plan_round_robin(shop::Planner& planner, const std::vector<shop::Problem>& problems,
                                          long plans, size_t offset, bool& all_equal,
                                          const std::vector<std::string>* expected) {
  std::vector<std::string> first(problems.size());
  for (long i = 0; i < plans; ++i) {
    const size_t k = (offset + static_cast<size_t>(i)) % problems.size();
    std::string p = printed(planner.plan(problems[k], {}));
    if (expected != nullptr && p != (*expected)[k]) all_equal = false;
    if (first[k].empty()) first[k] = std::move(p);
  }
  return first;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s PLANS FILES...\n", argv[0]);
    return 2;
  }
  const long plans = std::atol(argv[1]);
  lisp::Interpreter interpreter;
  shop::Loader loader(&interpreter);
  try {
    for (int i = 2; i < argc; ++i) {
      if (!std::filesystem::exists(argv[i])) {
        std::printf("skipped: %s absent\n", argv[i]);
        return 77;
      }
      loader.load_file(argv[i]);
    }
    const std::vector<shop::Problem>& problems = loader.problems();
    if (problems.empty()) throw Error("the files define no problem");
    const shop::Domain& domain = loader.domain_for(problems.front());
    const std::unique_ptr<shop::Evaluator> compiling = shop::make_interpreter_evaluator(interpreter);
    const auto shared = shop::Planner::compile(domain, *compiling);

    shop::Planner serial_planner(shared, *compiling);
    // One round first, the reference plans (and warm caches for the timed phases).
    bool unused = true;
    const std::vector<std::string> all =
        plan_round_robin(serial_planner, problems, static_cast<long>(problems.size()), 0, unused, nullptr);
    auto start = std::chrono::steady_clock::now();
    double cpu_start = process_cpu_seconds();
    bool serial_equal = true;
    (void)plan_round_robin(serial_planner, problems, plans, 0, serial_equal, &all);
    const double serial_seconds = seconds_since(start);
    const double serial_cpu = process_cpu_seconds() - cpu_start;

    bool threads_equal[2] = {true, true};
    start = std::chrono::steady_clock::now();
    cpu_start = process_cpu_seconds();
    std::vector<std::thread> threads;
    for (size_t t = 0; t < 2; ++t) {
      threads.emplace_back([&, t, forms = std::shared_ptr<shop::Evaluator>(compiling->fork())] {
        lisp::Heap heap;
        lisp::HeapScope scope(heap);
        shop::Planner planner(shared, *forms);
        try {
          (void)plan_round_robin(planner, problems, plans, t * problems.size() / 2, threads_equal[t], &all);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "thread %zu: %s\n", t, e.what());
          threads_equal[t] = false;
        }
      });
    }
    for (std::thread& t : threads) t.join();
    const double threaded_seconds = seconds_since(start);
    const double threaded_cpu = process_cpu_seconds() - cpu_start;

    const double serial_rate = static_cast<double>(plans) / serial_seconds;
    const double threaded_rate = 2.0 * static_cast<double>(plans) / threaded_seconds;
    const bool equal = serial_equal && threads_equal[0] && threads_equal[1];
    std::printf("%zu problems; 1 thread: %ld plans in %.2f s (%.0f plans/s); 2 threads: %ld plans in %.2f s "
                "(%.0f plans/s); ratio %.2f; CPU per plan %.0f us on 1 thread, %.0f us on 2; every plan equals the "
                "serial one: %s\n",
                problems.size(), plans, serial_seconds, serial_rate, 2 * plans, threaded_seconds, threaded_rate,
                threaded_rate / serial_rate, 1e6 * serial_cpu / static_cast<double>(plans),
                1e6 * threaded_cpu / static_cast<double>(2 * plans), equal ? "yes" : "no");
    return equal ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
