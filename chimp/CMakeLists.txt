# The CHIMP planner: one library. Add new sources to this list.
shopchimp_library(sc_chimp
  check/plan_check.cpp
  heuristics/value_ordering.cpp
  meta/guess_ordering.cpp
  meta/htn_expansion.cpp
  meta/htn_lookahead.cpp
  meta/htn_meta_constraint.cpp
  meta/htn_schema.cpp
  meta/htn_supply.cpp
  meta/htn_symmetry.cpp
  meta/move_duration.cpp
  meta/grounding.cpp
  meta/precedence.cpp
  meta/resource_scheduler.cpp
  meta/route_planning.cpp
  meta/state_variable_scheduler.cpp
  model/build_domain.cpp
  model/build_problem.cpp
  model/build_support.cpp
  model/domain.cpp
  model/load.cpp
  model/problem.cpp
  model/symbols.cpp
  network/network.cpp
  search/plan_export.cpp
  search/planner.cpp
  search/run_problem.cpp
  search/search.cpp
  search/state_timelines.cpp
  symbolic/symbolic_network.cpp
  temporal/allen.cpp
  temporal/relation_table.cpp
  temporal/stn.cpp
  temporal/stn_checker.cpp
)
# The CHIMP reader and the plan model only: CHIMP links no Lisp (checked by tests/link_closure).
target_link_libraries(sc_chimp PUBLIC sc_chimp_reader sc_plan sc_support fmt::fmt)
