shopchimp_test(verify_test verify_cli_test.cpp linearize_test.cpp json_reader_test.cpp race_verify_test.cpp tree_hint_test.cpp
               race_cases.cpp verify_cli.cpp)
target_include_directories(verify_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(verify_test PRIVATE sc_plan)
add_dependencies(verify_test shopchimp)
shopchimp_test(verify_oracle_test oracle_verify_test.cpp verify_cli.cpp ${PROJECT_SOURCE_DIR}/tests/shop_oracle/oracle_rows.cpp)
target_include_directories(verify_oracle_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(verify_oracle_test shopchimp)
