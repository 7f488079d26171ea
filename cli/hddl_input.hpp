#pragma once
// What `shop` and `validate` do with HDDL files: recognise them among the files given, read
// them and compile them for the SHOP engine (shop/hddl), plan, and check plans.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lisp/interpreter.hpp"
#include "parsers/hddl/syntax.hpp"
#include "shop/hddl/compile.hpp"
#include "support/limits.hpp"

namespace sc::cli {

struct HddlFiles {
  std::string domain;
  std::string problem;
  // Their SourceManager::global() ids once hddl_files has loaded them (0: not loaded yet),
  // so that they are read from disk once.
  uint32_t domain_id = 0;
  uint32_t problem_id = 0;
};

// nullopt when no file is HDDL (SHOP Lisp is then loaded as before). With HDDL files: one
// domain and one problem, in either order, and nothing else. A file that is neither HDDL nor
// SHOP Lisp (its first datum is not a parenthesised form) is an error naming the file.
std::optional<HddlFiles> hddl_files(const std::vector<std::string>& files);

struct HddlSession {
  parsers::hddl::Domain domain;
  parsers::hddl::Problem problem;
  shop::hddl::Compiled model;
  lisp::Interpreter interpreter;
};
std::unique_ptr<HddlSession> load_hddl(const HddlFiles& files, const shop::hddl::CompileOptions& options = {});

struct HddlPlanOptions {
  std::string format = "text";  // text | json | ipc (lisp: the SHOP engine's own plan)
  SearchLimits limits;
  bool stats = false;
  bool pull_up = true;
  bool cycle_avoidance = true;
  bool literal_order = true;
  bool lazy_binding = true;
  bool deferred_binding = true;
  bool failure_memo = true;
  bool settled_goals = true;
};
// Plans the problem; returns the exit code (0 plan, 1 none, 3 limit).
int plan_hddl(const HddlFiles& files, const HddlPlanOptions& options);

// Checks an IPC (or text/JSON) plan of the problem: with `steps_only` its actions replay from
// the initial state and reach the goal, else some decomposition of the initial task network
// yields exactly these actions (and the goal holds). Returns 0 valid, 1 invalid.
int validate_hddl(const HddlFiles& files, const std::string& plan_file, bool steps_only, const SearchLimits& limits);

}  // namespace sc::cli
