# The CHIMP planner: one library. Add new sources to this list.
shopchimp_library(sc_chimp
  symbolic/symbolic_network.cpp
  temporal/allen.cpp
  temporal/relation_table.cpp
  temporal/stn.cpp
  temporal/stn_checker.cpp
)
target_link_libraries(sc_chimp PUBLIC sc_support fmt::fmt)
