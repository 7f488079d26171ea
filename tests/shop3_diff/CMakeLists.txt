# Differential test against the real SHOP3 on generated problems; the comparison skips unless
# sbcl is on PATH and SHOP3_DIR is set (see docs/bench.md). Generated files go to the build dir.
shopchimp_test(shop3_diff_test shop3_diff_test.cpp shop3_client.cpp problem_generator.cpp ../shop_oracle/oracle_rows.cpp)
target_include_directories(shop3_diff_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shop3_diff_test PRIVATE fmt::fmt)
target_compile_definitions(shop3_diff_test PRIVATE SHOP3_DIFF_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(shop3_diff_test shopchimp)
