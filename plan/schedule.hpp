#pragma once
// Schedules and the numbers read off them. Every picture and table uses the earliest-start
// schedule: an action occupies [earliest_start, earliest_end).
#include <cstdint>
#include <functional>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

using DurationOf = std::function<int64_t(const Action&)>;
// One time unit per action: the default for SHOP plans, which carry no durations.
int64_t unit_duration(const Action& action);

// Gives a totally ordered plan its serial schedule: each action starts when the one before
// it ends (no slack anywhere), and the precedences become the chain 0 -> 1 -> ... -> n-1.
void schedule_serially(Plan& plan, const DurationOf& duration = unit_duration);
// The plan itself when all its actions have time windows, else a copy scheduled serially
// with unit durations (a plan without times is taken to be totally ordered).
Plan with_times(const Plan& plan);

// Multiplies every time window and timeline segment by `factor` (> 0) and relabels the unit,
// e.g. a post-passed plan in seconds to ms for a common axis with CHIMP. Schedules scale
// linearly with their durations, so the result is the schedule of the scaled durations.
void scale_times(Plan& plan, int64_t factor, const std::string& unit);

// Largest earliest end (0 for an empty plan or one without times).
int64_t makespan(const Plan& plan);
// Largest number of actions that run at the same instant in the earliest-start schedule.
// An action of duration 0 counts at its start instant.
size_t max_parallelism(const Plan& plan);

}  // namespace sc::plan
