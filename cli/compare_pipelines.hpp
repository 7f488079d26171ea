#pragma once
// The planners `shopchimp compare` measures, as evaluation pipelines:
//   shop              SHOP2's first plan, scheduled serially under the model
//   shop+postpass     that plan after the resource-only post-pass (the thesis's)
//   shop+causal       that plan after the causally safe post-pass (shop/causal)
//   chimp-translated  CHIMP on the SHOP2 domain translated by translators/ (strict)
//   chimp-parallel    the same with the translation's --parallel ordering
//   chimp             CHIMP on a hand-written domain and problem, when given
// Every SHOP-side duration and resource comes from one model; the translation takes its
// Duration/ResourceUsage from the same model, so the makespans compare planners. Only the
// hand-written CHIMP domain brings its own durations (the report says so).
// Validity: SHOP2's plan and the earliest-start order of each post-passed or translated plan
// are replayed in SHOP2 (shop::PlanReplayer); the post-passes' details also count failing
// random linearisations, and shop+causal is valid only when none fails. CHIMP plans are also
// re-verified by chimp/check (--check).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chimp/search/planner.hpp"
#include "evaluation/pipeline.hpp"
#include "plan/execution_model.hpp"
#include "support/limits.hpp"

namespace sc::cli {

// Durations and resources of every pipeline: the execution model (docs/execution-model.md),
// whose unit must convert to ms.
struct TimingModel {
  std::string path;
  plan::ExecutionModel model;
  [[nodiscard]] int64_t ms_per_unit() const { return model.ms_per_unit(); }
  [[nodiscard]] const std::string& unit() const { return model.time_unit(); }
  // sc::Error for a malformed model or one whose unit has no ms factor.
  static TimingModel load(const std::string& path);
};

// Random linearisations of each post-passed order replayed in SHOP2 (fixed seed: the same
// campaign reports the same counts).
constexpr size_t kLinearisationSamples = 100;
constexpr uint64_t kLinearisationSeed = 1;

// Receives each translation's one-screen summary (exact or not, counts per construct kind):
// the caller shows it once per domain and mode instead of every warning line. `domain` is
// the SHOP2 domain's name, `problem` the problem it was translated with.
using TranslationSummarySink = std::function<void(const std::string& domain, bool parallel, const std::string& problem,
                                                  const std::string& summary)>;

struct PipelineSettings {
  const TimingModel* model = nullptr;
  SearchLimits limits;  // per pipeline and problem
  // The decomposition check of chimp-translated follows CHIMP's tree (docs/validate.md).
  bool tree_hint = true;
  // How every CHIMP pipeline searches (`chimp`'s flags, cli/chimp_options.hpp); its limits
  // are replaced by `limits`.
  chimp::search::PlannerOptions chimp;
  // Adds the `chimp` pipeline: CHIMP on each problem's hand-written domain and problem
  // (ProblemEntry::chimp_domain / chimp_problem; a problem without them gets "unavailable").
  bool hand_written_chimp = false;
  TranslationSummarySink translation_summary;
};

std::unique_ptr<evaluation::Pipelines> make_compare_pipelines(const PipelineSettings& settings);

}  // namespace sc::cli
