shopchimp_library(sc_plan
  check.cpp
  compare.cpp
  dot_tree.cpp
  gantt_svg.cpp
  ipc_reader.cpp
  ipc_writer.cpp
  json.cpp
  json_writer.cpp
  plan_reader.cpp
  plan_sexp.cpp
  plan_text.cpp
  postpass.cpp
  resource_map.cpp
  schedule.cpp
)
target_link_libraries(sc_plan PUBLIC sc_support fmt::fmt)
