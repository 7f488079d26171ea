shopchimp_library(sc_plan
  check.cpp
  json.cpp
  json_writer.cpp
  plan_reader.cpp
  plan_sexp.cpp
  plan_text.cpp
  schedule.cpp
)
target_link_libraries(sc_plan PUBLIC sc_support fmt::fmt)
