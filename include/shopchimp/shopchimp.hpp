#pragma once
// The shopchimp library: load a SHOP2/SHOP3 domain and its problems, plan them, translate
// them to CHIMP, plan with CHIMP, post-pass a plan under an execution model, validate a plan,
// and read and write plans. A call that cannot do its job throws shopchimp::Error (bad input,
// with file:line:col) or shopchimp::LimitReached; nothing here exits the process or prints.
//
// Threads: a ShopSession is used by one thread at a time, and different sessions can be
// used on different threads at once (each plans in a context of its own: symbol table,
// source texts and Lisp heap; docs/library.md). The CHIMP calls, ExecutionModel and
// read_plan_text keep their texts in the process's default context. A ChimpDomain and its
// ChimpProblems are read-only while planning: any number of threads may call plan_chimp on
// them at once, and load further problems onto the same domain meanwhile (the domain's
// names are locked).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "shopchimp/diagnostics.hpp"
#include "shopchimp/options.hpp"
#include "shopchimp/plan.hpp"
#include "shopchimp/results.hpp"

namespace shopchimp {

// Durations and resources of a plan's actions (docs/execution-model.md).
class SHOPCHIMP_API ExecutionModel {
 public:
  static ExecutionModel load_file(const std::string& path);
  // `name` is what diagnostics call the text.
  static ExecutionModel parse(const std::string& name, const std::string& text);
  ~ExecutionModel();
  ExecutionModel(ExecutionModel&&) noexcept;
  ExecutionModel& operator=(ExecutionModel&&) noexcept;
  [[nodiscard]] const std::string& time_unit() const;

  struct Impl;
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  explicit ExecutionModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct TranslateOptions {
  const ExecutionModel* model = nullptr;  // gives CHIMP the operators' durations and resources
  bool parallel = false;                  // ordered subtasks keep only their planning order
  Limits limits;                          // time and memory of the translation (nodes unused)
};

// SHOP files loaded in order as Lisp's `load` does them (domain, helper functions, problems),
// and what can be done with the problems they define. The domain is compiled once per
// domain and reused by every plan().
class SHOPCHIMP_API ShopSession {
 public:
  ShopSession();
  ~ShopSession();
  ShopSession(ShopSession&&) noexcept;
  ShopSession& operator=(ShopSession&&) noexcept;

  // Top-level forms run under `limits` (a file holding (loop) ends with LimitReached).
  void load_file(const std::string& path, const Limits& limits = {});
  void load_text(const std::string& name, const std::string& text, const Limits& limits = {});
  // Problem names in definition order, as SHOP prints them (upper case).
  [[nodiscard]] std::vector<std::string> problems() const;
  // Warnings of loading and of the domain and problem checks, in the order they were found.
  [[nodiscard]] const std::vector<Diagnostic>& warnings() const;

  // `problem` is read like a Lisp symbol; empty: the files must define exactly one problem.
  ShopPlans plan(const std::string& problem = "", const ShopOptions& options = {});
  Translation translate(const std::string& problem, const TranslateOptions& options = {});
  // The causal post-pass: the resource-only post-pass that also keeps every causal
  // dependency of `serial` (which must replay), so that every linearisation replays.
  Postpass parallelize_causal(const std::string& problem, const Plan& serial, const ExecutionModel& model);
  // `plan` as the engines write it (SHOP or CHIMP); an IPC plan: validate_file().
  Validation validate(const std::string& problem, const Plan& plan, const ValidateOptions& options = {});
  // A plan file in any format shopchimp writes (text, Lisp, JSON, IPC); `which` from 1.
  Validation validate_file(const std::string& problem, const std::string& plan_path, const ValidateOptions& options = {},
                           size_t which = 1);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// A CHIMP domain (.ddl) and problem (.pdl). A problem keeps its domain alive.
class SHOPCHIMP_API ChimpDomain {
 public:
  static ChimpDomain load_file(const std::string& path);
  static ChimpDomain parse(const std::string& name, const std::string& text);
  [[nodiscard]] const std::vector<Diagnostic>& warnings() const;

  struct Impl;
  [[nodiscard]] const std::shared_ptr<const Impl>& impl() const { return impl_; }

 private:
  explicit ChimpDomain(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

class SHOPCHIMP_API ChimpProblem {
 public:
  static ChimpProblem load_file(const std::string& path, const ChimpDomain& domain);
  static ChimpProblem parse(const std::string& name, const std::string& text, const ChimpDomain& domain);
  [[nodiscard]] const std::vector<Diagnostic>& warnings() const;

  struct Impl;
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  explicit ChimpProblem(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

// Plans with CHIMP; `check` re-verifies a found plan independently (ChimpResult::check_problems).
SHOPCHIMP_API ChimpResult plan_chimp(const ChimpProblem& problem, const ChimpOptions& options = {},
                                     const Limits& limits = {}, bool check = false);

// The resource-only post-pass of a totally ordered plan (the thesis's baseline).
SHOPCHIMP_API Postpass parallelize(const Plan& serial, const ExecutionModel& model);

// Reading and writing plans. `which` (from 1) selects a plan of a file holding several.
SHOPCHIMP_API Plan read_plan_file(const std::string& path, size_t which = 1);
SHOPCHIMP_API Plan read_plan_text(const std::string& name, const std::string& text, size_t which = 1);
SHOPCHIMP_API std::string plan_to_json(const Plan& plan);
SHOPCHIMP_API std::string plan_to_ipc(const Plan& plan);
// One action a line, "(!OP A B)", as `shopchimp shop` prints a plan's steps.
SHOPCHIMP_API std::string plan_to_text(const Plan& plan);
// Writes `text` (e.g. plan_to_json(p)) to `path` whole or not at all.
SHOPCHIMP_API void write_text_file(const std::string& path, const std::string& text);

// The resident set of this process in KiB (Linux; 0 elsewhere), for a program that watches
// its memory while it replans.
SHOPCHIMP_API long resident_kib();

}  // namespace shopchimp
