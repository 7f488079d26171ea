shopchimp_library(sc_shop_causal
  bookkeeping.cpp
  plan_replayer.cpp
  order_check.cpp
)
target_link_libraries(sc_shop_causal PUBLIC sc_shop sc_plan sc_lisp_reader sc_lisp_values sc_support fmt::fmt)
