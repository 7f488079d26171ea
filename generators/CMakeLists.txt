# Seeded problem generators for the thesis's evaluation campaigns (Tables C.1 and C.2).
shopchimp_library(sc_generators
  dwr_problem.cpp
  race_problem.cpp
  race_world.cpp
  seeded_random.cpp
)
target_link_libraries(sc_generators PUBLIC sc_support fmt::fmt)
