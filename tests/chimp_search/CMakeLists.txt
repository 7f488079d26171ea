shopchimp_test(chimp_search_test
  backjump_test.cpp
  coffee_test.cpp
  ended_supports_test.cpp
  fixed_task_test.cpp
  grounding_test.cpp
  forward_check_test.cpp
  insertion_test.cpp
  lookahead_test.cpp
  merge_supports_test.cpp
  meta_constraints_test.cpp
  oracle_test.cpp
  refutation_memo_test.cpp
  restart_test.cpp
  search_units_test.cpp
  stn_explanation_test.cpp
  state_timelines_test.cpp
  test_paths.cpp
)
target_link_libraries(chimp_search_test PRIVATE sc_chimp sc_plan sc_generators)
target_include_directories(chimp_search_test PRIVATE ${PROJECT_SOURCE_DIR})
