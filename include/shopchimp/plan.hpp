#pragma once
// The one plan model (public: the library API's plans, include/shopchimp/shopchimp.hpp). SHOP plans (totally ordered), post-passed SHOP plans (partially
// ordered by shared resources) and CHIMP plans (flexible time windows) are all converted to
// this form, so that validation output, Gantt charts, JSON/IPC output and the comparison
// are written once. Everything here is display-ready text plus integer times; engines keep
// their own richer internal models.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sc::plan {

// Flexible time window of an action, in the plan's time unit (CHIMP: ms; serial SHOP plans
// and post-passed plans: one unit per action unless durations are supplied).
struct TimeWindow {
  int64_t earliest_start = 0;
  int64_t latest_start = 0;
  int64_t earliest_end = 0;
  int64_t latest_end = 0;
};

struct Action {
  std::string name;               // as printed by the engine, e.g. "!MOVE_BASE" or "!move_base"
  std::vector<std::string> args;  // printed arguments
  std::string cost;               // printed cost ("1.0"); empty when the engine has none
  std::optional<TimeWindow> time;
  std::vector<std::string> resources;  // resources / state variables the action occupies
  int task = -1;                       // index of its node in Plan::tree, -1 if no tree
};

// One value of a state variable over time: the state fluent that held it, with its
// earliest start and earliest end in the network, and the actions that made it hold and
// ended it (indices into Plan::actions, -1 for the initial state / a value still holding at
// the end of the plan).
struct StateSegment {
  std::string value;  // printed arguments other than the variable's key, e.g. "counter1"
  int64_t earliest_start = 0;
  int64_t earliest_end = 0;
  int opened_by = -1;
  int closed_by = -1;
};

// A state variable (CHIMP's (StateVariable P i v): the fluents P(...) with v at argument
// i), e.g. "RobotAt(pr2)", and the values it takes in earliest-start order.
struct StateTimeline {
  std::string name;
  std::vector<StateSegment> segments;
};

// A node of the decomposition tree: a compound task with its method, or a primitive task
// pointing at its action.
struct TaskNode {
  std::string name;
  std::vector<std::string> args;
  std::string method;  // method (and branch) used; empty for primitives
  int parent = -1;
  std::vector<int> children;
  int action = -1;  // index into Plan::actions for primitive tasks
};

struct Plan {
  std::string planner;          // "shop", "shop+postpass", "chimp"
  std::string problem;          // problem name, empty if unknown
  std::string time_unit;        // "ms" for CHIMP; empty = abstract units (1 per action)
  std::vector<Action> actions;  // serial order (SHOP) or earliest-start order (CHIMP)
  std::vector<TaskNode> tree;   // may be empty; roots have parent -1
  // Ordering edges between actions (from, to): "from must end before to starts".
  // A totally ordered SHOP plan may leave this empty and the actions without time windows;
  // plan/schedule.hpp (schedule_serially) then gives it the chain and the serial schedule.
  std::vector<std::pair<int, int>> precedences;
  std::string total_cost;  // printed, empty if none
  // State-variable timelines in declaration order; only CHIMP plans have them (needs times).
  std::vector<StateTimeline> timelines;
};

}  // namespace sc::plan

namespace shopchimp {
// The library API names the plan model in its own namespace.
using sc::plan::Action;
using sc::plan::Plan;
using sc::plan::StateSegment;
using sc::plan::StateTimeline;
using sc::plan::TaskNode;
using sc::plan::TimeWindow;
}  // namespace shopchimp
