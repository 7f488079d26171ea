shopchimp_test(plan_tests
  check_test.cpp
  cli_chimp_gantt_test.cpp
  cli_compare_test.cpp
  cli_parallelize_test.cpp
  compare_test.cpp
  dot_tree_test.cpp
  execution_model_test.cpp
  gantt_svg_test.cpp
  ipc_test.cpp
  json_writer_test.cpp
  plan_reader_test.cpp
  postpass_test.cpp
  postpass_model_test.cpp
  schedule_test.cpp
  test_support.cpp
)
target_link_libraries(plan_tests PRIVATE sc_plan)
add_dependencies(plan_tests shopchimp)  # the CLI tests run the program

shopchimp_test(causal_tests causal_test.cpp test_support.cpp)
target_link_libraries(causal_tests PRIVATE sc_shop_causal sc_shop_loader sc_plan)
