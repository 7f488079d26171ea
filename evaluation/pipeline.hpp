#pragma once
// What a comparison records of one way of producing a plan (a *pipeline*: SHOP2 serial,
// SHOP2 + a post-pass, CHIMP on the translated domain, CHIMP on a hand-written domain, ...),
// and the interface through which the campaign runner plans a problem with all of them.
// The runner knows nothing about the planners: concrete pipelines are plugged in by the CLI
// (cli/compare_pipelines.*), tests plug in their own.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/problem_set.hpp"
#include "plan/plan.hpp"

namespace sc::evaluation {

// What became of one pipeline on one problem.
enum class Outcome { Plan, NoPlan, Limit, Error, Unavailable };
// "ok", "no-plan", "limit", "error", "unavailable": the first word of the status column.
std::string outcome_word(Outcome outcome);

// The valid column: yes / no / - (not checked, or no plan to check).
enum class Validity { Yes, No, Unchecked };
std::string validity_word(Validity validity);

// How many random linearisations of a plan's partial order were replayed in SHOP2, and how
// many of them failed: the measure of how much a post-pass or CHIMP overlapped unsafely.
struct LinearisationCount {
  size_t failing = 0;
  size_t samples = 0;
};

struct PipelineResult {
  std::string pipeline;
  Outcome outcome = Outcome::Error;
  std::string detail;              // why it failed, or how validity was decided; one line
  std::optional<plan::Plan> plan;  // times in ms, present when outcome == Plan
  double planning_ms = 0;          // measured, including the stages it builds on
  bool measured = true;            // false: no planning time to report (unavailable, crashed)
  Validity valid = Validity::Unchecked;
  std::optional<LinearisationCount> linearisations;  // post-passed and translated plans
  // "ok" or "<word>: <detail>" for the other outcomes.
  [[nodiscard]] std::string status() const;
};

// One problem planned by every pipeline.
struct ProblemResult {
  std::string problem;  // ProblemEntry::name
  size_t size = 0;      // ProblemEntry-independent measure reported by the planners
  std::vector<PipelineResult> pipelines;
};

// The pipelines of a comparison, planned one problem at a time.
class Pipelines {
 public:
  virtual ~Pipelines() = default;
  // Names in report order.
  [[nodiscard]] virtual std::vector<std::string> names() const = 0;
  // Plans `problem` with every pipeline, in names() order. `starting(name)` is called
  // before each pipeline (for the progress display). Planning failures become outcomes;
  // only unreadable input throws (sc::Error).
  virtual ProblemResult run(const ProblemEntry& problem, const std::function<void(const std::string&)>& starting) = 0;
};

}  // namespace sc::evaluation
