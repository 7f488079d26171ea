#include "fake_pipelines.hpp"

#include <cstdlib>
#include <string>

namespace sc::evaluation::test {

namespace {

plan::Plan chains(int actions, int chain_count) {
  plan::Plan p;
  p.planner = "fake";
  p.time_unit = "ms";
  for (int i = 0; i < actions; ++i) {
    plan::Action a;
    a.name = "!step";
    a.args = {std::to_string(i)};
    int position = i / chain_count;
    a.resources = {"chain" + std::to_string(i % chain_count)};
    a.time = plan::TimeWindow{position * 10, position * 10, position * 10 + 10, position * 10 + 10};
    if (i >= chain_count) p.precedences.emplace_back(i - chain_count, i);
    p.actions.push_back(std::move(a));
  }
  return p;
}

}  // namespace

ProblemResult FakePipelines::run(const ProblemEntry& problem, const std::function<void(const std::string&)>& starting) {
  int planned = 0;
  for (const auto& [name, count] : runs) planned += count;
  if (planned == interrupt_at) throw Interrupted();
  if (problem.name == crash_on) std::abort();
  ++runs[problem.name];
  int n = std::stoi(problem.name.substr(1));
  ProblemResult out;
  out.problem = problem.name;
  out.size = static_cast<size_t>(n) * 3;
  starting("serial");
  PipelineResult serial{"serial", Outcome::Plan, "replays", chains(n, 1), 1.0 * n, true, Validity::Yes, std::nullopt};
  starting("half");
  // Of 10 random linearisations of the two chains, n - 1 fail.
  PipelineResult half{"half",  Outcome::Plan, "", chains(n, 2), 2.0 * n, true, n % 2 == 0 ? Validity::Yes : Validity::No,
                      LinearisationCount{static_cast<size_t>(n - 1), 10}};
  starting("none");
  PipelineResult none{"none", Outcome::NoPlan, "never plans", std::nullopt, 0.5, true, Validity::Unchecked, std::nullopt};
  out.pipelines = {serial, half, none};
  return out;
}

std::vector<ProblemEntry> fake_problems(int count) {
  std::vector<ProblemEntry> out;
  for (int i = 1; i <= count; ++i) out.push_back({"P" + std::to_string(i), {}, {}, {}, {}});
  return out;
}

}  // namespace sc::evaluation::test
