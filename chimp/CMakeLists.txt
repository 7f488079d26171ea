# The CHIMP planner: one library. Add new sources to this list.
shopchimp_library(sc_chimp
  model/build_domain.cpp
  model/build_problem.cpp
  model/build_support.cpp
  model/domain.cpp
  model/load.cpp
  model/problem.cpp
  model/symbols.cpp
  symbolic/symbolic_network.cpp
  temporal/allen.cpp
  temporal/relation_table.cpp
  temporal/stn.cpp
  temporal/stn_checker.cpp
)
target_link_libraries(sc_chimp PUBLIC sc_support sc_parsers fmt::fmt)
