#pragma once
// Pipelines with results known in advance, so the campaign machinery (folder, resume,
// shards, merge, CSV, reports) is tested without planners and with fixed "measured" times.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "evaluation/pipeline.hpp"

namespace sc::evaluation::test {

// Thrown by FakePipelines to simulate a campaign killed in the middle of a problem.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// Problem "Pn" (n = 1, 2, ...): pipeline "serial" plans n actions of 10 ms one after the
// other (makespan 10n, planning time n ms, valid); pipeline "half" plans n actions of 10 ms
// in two independent chains (makespan 10 * ceil(n/2), planning 2n ms, not valid when n is
// odd); pipeline "none" never finds a plan.
class FakePipelines : public Pipelines {
 public:
  [[nodiscard]] std::vector<std::string> names() const override { return {"serial", "half", "none"}; }
  ProblemResult run(const ProblemEntry& problem, const std::function<void(const std::string&)>& starting) override;

  std::map<std::string, int> runs;  // problem -> how often it was planned
  int interrupt_at = -1;            // throw Interrupted when this many problems have been planned
  std::string crash_on;             // abort() the process while planning this problem
};

std::vector<ProblemEntry> fake_problems(int count);

}  // namespace sc::evaluation::test
