#pragma once
// The record of one finished problem as the campaign folder keeps it
// (DIR/problems/<problem>/result.tsv), and results.csv built from such records. A record
// holds everything the reports need besides the plans themselves, so reports can be
// rebuilt from the folder alone (after a resume, or after merging shards).
//
// result.tsv (tab-separated, '\t' and newlines in texts replaced by blanks):
//   problem <TAB> NAME <TAB> SIZE
//   pipeline <TAB> ACTIONS <TAB> MAKESPAN_MS <TAB> PLANNING_MS <TAB> MAX_PARALLELISM <TAB> VALID <TAB>
//     FAILING_LINEARISATIONS <TAB> STATUS <TAB> DETAIL
//   ... one line per pipeline; '-' for numbers a pipeline without plan does not have.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/pipeline.hpp"

namespace sc::evaluation {

struct RecordRow {
  std::string pipeline;
  std::string actions = "-";      // plan length
  std::string makespan_ms = "-";  // earliest-start schedule
  std::string planning_ms = "-";  // measured, one decimal
  std::string max_parallelism = "-";
  std::string valid = "-";        // yes / no / -
  std::string failing_linearisations = "-";  // "F/N": F of N replayed random linearisations fail
  std::string status;             // ok, no-plan: ..., limit: ..., error: ..., unavailable: ...
  std::string detail;             // how validity was decided, or nothing
  [[nodiscard]] bool has_plan() const { return actions != "-"; }
};

struct ProblemRecord {
  std::string problem;
  size_t size = 0;
  std::vector<RecordRow> rows;
};

// The pipeline's row, or null.
const RecordRow* find_row(const ProblemRecord& record, const std::string& pipeline);
// A numeric cell ("165000", "12.5") as a number; nullopt for "-" and anything else.
std::optional<double> cell_number(const std::string& text);

ProblemRecord make_record(const ProblemResult& result);
std::string record_text(const ProblemRecord& record);
// Reads a record registered in SourceManager::global(); sc::Error at a malformed line.
ProblemRecord read_record(uint32_t file);
ProblemRecord load_record(const std::string& path);

// Header exactly problem,pipeline,actions,makespan_ms,planning_ms,valid,status; one row per
// problem and pipeline in the given order; fields with ',' or '"' quoted as RFC 4180 says.
std::string results_csv(const std::vector<ProblemRecord>& records);
// linearisations.csv beside it (results.csv keeps its fixed header): header
// problem,pipeline,failing,samples; one row per problem and pipeline whose linearisations
// were replayed, in the given order.
std::string linearisations_csv(const std::vector<ProblemRecord>& records);

}  // namespace sc::evaluation
