shopchimp_test(evaluation_tests
  campaign_test.cpp
  cli_compare_test.cpp
  fake_pipelines.cpp
  manifest_test.cpp
  progress_test.cpp
  report_render_test.cpp
  report_test.cpp
  translate_model_cli_test.cpp
  common_options_cli_test.cpp
  ../plan/test_support.cpp
)
target_include_directories(evaluation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan)
target_link_libraries(evaluation_tests PRIVATE sc_evaluation sc_plan)
add_dependencies(evaluation_tests shopchimp)  # the CLI tests run the program
