shopchimp_library(sc_shop_hddl
  compile.cpp
  plan_vocabulary.cpp
  settled_goals.cpp
  state_key.cpp
)
target_link_libraries(sc_shop_hddl PUBLIC sc_parsers sc_shop sc_plan sc_lisp sc_support fmt::fmt)
