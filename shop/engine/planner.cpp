#include "shop/engine/planner.hpp"

#include <pthread.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <functional>

#include "shop/engine/compiler.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/search.hpp"

namespace sc::shop {

namespace {

// Deep plans recurse deeply (blocks-300: ~2000 plan steps plus prover recursion); the
// search runs on a thread with a large stack and checks its depth against it.
constexpr size_t kSearchStack = size_t{1} << 30;

struct ThreadJob {
  std::function<void(const char*, size_t)> body;
  std::exception_ptr error;
};

void* run_job(void* p) {
  auto* job = static_cast<ThreadJob*>(p);
  char base = 0;
  try {
    job->body(&base, kSearchStack);
  } catch (...) {
    job->error = std::current_exception();
  }
  return nullptr;
}

void run_on_big_stack(const std::function<void(const char*, size_t)>& body) {
  ThreadJob job{body, nullptr};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kSearchStack);
  pthread_t thread;
  if (pthread_create(&thread, &attr, run_job, &job) != 0) {
    pthread_attr_destroy(&attr);
    body(nullptr, 0);  // no thread available: run here without the depth check
    return;
  }
  pthread_attr_destroy(&attr);
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace

std::optional<PlanOptions::Which> PlanOptions::parse_which(std::string_view name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!s.empty() && s[0] == ':') s.erase(0, 1);
  if (s == "first") return Which::First;
  if (s == "all") return Which::All;
  if (s == "shallowest") return Which::Shallowest;
  if (s == "all-shallowest") return Which::AllShallowest;
  if (s == "id-first") return Which::IdFirst;
  if (s == "id-all") return Which::IdAll;
  return std::nullopt;
}

struct Planner::Impl {
  Evaluator* evaluator = nullptr;
  std::unique_ptr<Evaluator> owned;
  engine::CompiledDomain compiled;
};

Planner::Planner(const Domain& domain, Evaluator& evaluator) : impl_(std::make_unique<Impl>()) {
  impl_->evaluator = &evaluator;
  impl_->compiled = engine::compile_domain(domain, evaluator);
}

Planner::Planner(const Domain& domain, std::unique_ptr<Evaluator> owned) : impl_(std::make_unique<Impl>()) {
  impl_->owned = std::move(owned);
  impl_->evaluator = impl_->owned.get();
  impl_->compiled = engine::compile_domain(domain, *impl_->evaluator);
}

Planner::~Planner() = default;

PlanResult Planner::plan(const Problem& problem, const PlanOptions& options) {
  engine::CompiledTasks tasks = engine::compile_problem_tasks(impl_->compiled, problem.tasks, problem.loc, *impl_->evaluator);
  PlanResult result;
  run_on_big_stack([&](const char* base, size_t size) {
    engine::Search search(impl_->compiled, *impl_->evaluator, options);
    if (base != nullptr) search.set_stack(base, size);
    search.load_state(problem);
    result = search.run(tasks, problem.loc);
  });
  return result;
}

ReplayResult Planner::replay(const Problem& problem, const std::vector<Value>& actions) {
  ReplayResult result;
  run_on_big_stack([&](const char* base, size_t size) {
    engine::Search search(impl_->compiled, *impl_->evaluator, PlanOptions{});
    if (base != nullptr) search.set_stack(base, size);
    search.load_state(problem);
    result = search.replay(actions);
  });
  return result;
}

}  // namespace sc::shop
