shopchimp_test(hddl_tests
  reader_test.cpp
  errors_test.cpp
  compile_test.cpp
  cli_test.cpp
  ipc_benchmark_test.cpp
  techniques_test.cpp
  settled_goals_test.cpp
  ../plan/test_support.cpp  # read_file for the shared CLI fixture (../plan/cli_test.hpp)
)
target_link_libraries(hddl_tests PRIVATE sc_parsers sc_shop_hddl)
add_dependencies(hddl_tests shopchimp)  # the CLI tests run the program
