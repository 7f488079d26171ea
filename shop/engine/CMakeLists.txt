shopchimp_library(sc_shop
  state.cpp
  compiler.cpp
  prover.cpp
  task_network.cpp
  protections.cpp
  search.cpp
  search_guide.cpp
  search_hint.cpp
  named_symbols.cpp
  planner.cpp
  stack_room.cpp
  interpreter_evaluator.cpp
)
target_link_libraries(sc_shop PUBLIC sc_shop_model sc_lisp sc_lisp_values sc_support fmt::fmt pthread)
