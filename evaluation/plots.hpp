#pragma once
// The report's two plots as inline SVG (no XML declaration; class="plot"):
//  - makespan per problem per pipeline: grouped bars, one colour per pipeline;
//  - planning time against problem size: one point per problem and pipeline, planning time
//    on a log scale (powers of ten), times under 0.1 ms drawn at 0.1 ms.
// Only pipelines with a plan contribute a bar or a point. Same input, same bytes.
#include <string>
#include <vector>

#include "evaluation/result_record.hpp"

namespace sc::evaluation {

std::string makespan_plot_svg(const std::vector<ProblemRecord>& records, const std::vector<std::string>& pipelines);
std::string planning_time_plot_svg(const std::vector<ProblemRecord>& records,
                                   const std::vector<std::string>& pipelines);
// The colour of the i-th pipeline in both plots (and the report's legend).
std::string pipeline_colour(size_t index);

}  // namespace sc::evaluation
