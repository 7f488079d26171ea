// shop_thread_throughput PLANS FILES...: plans the problems of FILES (a SHOP domain and its
// problems) PLANS times round robin on one thread, then PLANS times on each of two threads
// sharing one compiled domain, and prints both rates, their ratio and whether every threaded
// plan equals the serial one. It also prints the process CPU time per plan of each phase: on
// a machine that others load too, the wall-time ratio says how many cores were free, while
// equal CPU times per plan say that the threads do not slow each other down. Before the two
// threads run at once, they run once one after the other ("in turn"): the same forks, heaps
// and work in a process with threads, never two at once, so that the CPU time of "in turn"
// against "at once" is what running at the same time costs (docs/library.md). Exit 0 when
// every plan is equal, 1 when not, 2 for bad input, 77 when a file is absent (ctest's skip).
//
// The domain is compiled once through the loader's interpreter; the serial planner plans
// through that evaluator, each thread through a fork of it (Evaluator::fork) in a heap of its
// own, so domains with Lisp forms (eval, call, assign) qualify as well.
#include <sys/resource.h>
#include <sys/time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>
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

// What a phase cost the whole process: wall time, user and system CPU time, minor page faults
// and voluntary context switches (a thread that sleeps on a contended lock switches).
struct Usage {
  double wall = 0;
  double user = 0;
  double sys = 0;
  long faults = 0;
  long switches = 0;
};

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

// Runs `phase` and measures it.
template <typename Phase>
Usage measured(Phase&& phase) {
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  const auto start = std::chrono::steady_clock::now();
  phase();
  const double wall = seconds_since(start);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  return {wall, seconds(after.ru_utime) - seconds(before.ru_utime), seconds(after.ru_stime) - seconds(before.ru_stime),
          after.ru_minflt - before.ru_minflt, after.ru_nvcsw - before.ru_nvcsw};
}

// "N plans in W s (R plans/s), CPU per plan C us (user U, sys S), F page faults and K
// context switches per 1000 plans".
std::string describe(const Usage& u, long plans) {
  const double n = static_cast<double>(plans);
  char line[256];
  std::snprintf(line, sizeof line,
                "%ld plans in %.2f s (%.0f plans/s), CPU per plan %.1f us (user %.1f, sys %.1f), %.1f page faults and "
                "%.1f context switches per 1000 plans",
                plans, u.wall, n / u.wall, 1e6 * (u.user + u.sys) / n, 1e6 * u.user / n, 1e6 * u.sys / n,
                1e3 * static_cast<double>(u.faults) / n, 1e3 * static_cast<double>(u.switches) / n);
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  // --only PHASE runs the reference round and that phase alone (serial, turn or once), for a
  // profiler that samples one phase.
  std::string only;
  int first_arg = 1;
  if (argc > 2 && std::strcmp(argv[1], "--only") == 0) {
    only = argv[2];
    first_arg = 3;
  }
  if (argc < first_arg + 2 || (!only.empty() && only != "serial" && only != "turn" && only != "once")) {
    std::fprintf(stderr, "usage: %s [--only serial|turn|once] PLANS FILES...\n", argv[0]);
    return 2;
  }
  const long plans = std::atol(argv[first_arg]);
  const auto runs = [&](const char* phase) { return only.empty() || only == phase; };
  lisp::Interpreter interpreter;
  shop::Loader loader(&interpreter);
  try {
    for (int i = first_arg + 1; i < argc; ++i) {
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
    bool serial_equal = true;
    const Usage serial = measured([&] {
      if (runs("serial")) (void)plan_round_robin(serial_planner, problems, plans, 0, serial_equal, &all);
    });

    // The forks' phases: each of two threads plans PLANS times through a fork in a heap of its
    // own, first one thread after the other ("in turn": the same work and the same code as the
    // parallel phase, in a process that has threads, but never two at once), then both at once.
    const auto run_forks = [&](bool at_once, bool (&equal)[2]) {
      const auto work = [&](size_t t, const std::shared_ptr<shop::Evaluator>& forms) {
        lisp::Heap heap;
        lisp::HeapScope scope(heap);
        shop::Planner planner(shared, *forms);
        try {
          (void)plan_round_robin(planner, problems, plans, t * problems.size() / 2, equal[t], &all);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "thread %zu: %s\n", t, e.what());
          equal[t] = false;
        }
      };
      std::vector<std::shared_ptr<shop::Evaluator>> forks;
      for (size_t t = 0; t < 2; ++t) forks.emplace_back(compiling->fork());
      return measured([&] {
        std::vector<std::thread> threads;
        for (size_t t = 0; t < 2; ++t) {
          threads.emplace_back(work, t, forks[t]);
          if (!at_once) threads.back().join();
        }
        for (std::thread& t : threads)
          if (t.joinable()) t.join();
      });
    };
    bool turn_equal[2] = {true, true};
    bool threads_equal[2] = {true, true};
    const Usage turn = runs("turn") ? run_forks(false, turn_equal) : Usage{};
    const Usage threaded = runs("once") ? run_forks(true, threads_equal) : Usage{};

    const bool equal = serial_equal && turn_equal[0] && turn_equal[1] && threads_equal[0] && threads_equal[1];
    std::printf("%zu problems\n", problems.size());
    if (runs("serial")) std::printf("1 thread:           %s\n", describe(serial, plans).c_str());
    if (runs("turn")) std::printf("2 threads in turn:  %s\n", describe(turn, 2 * plans).c_str());
    if (runs("once")) std::printf("2 threads at once:  %s\n", describe(threaded, 2 * plans).c_str());
    if (only.empty()) std::printf("ratio of the rates, at once / 1 thread: %.2f\n", 2.0 * serial.wall / threaded.wall);
    std::printf("every plan equals the serial one: %s\n", equal ? "yes" : "no");
    return equal ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
