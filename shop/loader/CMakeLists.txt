shopchimp_library(sc_shop_loader
  forms.cpp
  domain_parser.cpp
  pddl_translate.cpp
  problem_parser.cpp
  include_search.cpp
  loader.cpp
  checks.cpp
)
target_link_libraries(sc_shop_loader PUBLIC sc_lisp_reader sc_lisp sc_lisp_values sc_support fmt::fmt)
