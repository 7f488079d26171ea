# shop3_same_run: shopchimp against the real SHOP3 in the same run (optional: needs SBCL and
# $SHOP3_DIR at run time, skips with a message without them). See docs/bench.md.
add_executable(shop3_same_run
  shop3_same_run.cpp
  ${PROJECT_SOURCE_DIR}/tests/shop3_diff/shop3_client.cpp
  ${PROJECT_SOURCE_DIR}/tests/shop_oracle/oracle_rows.cpp)
target_include_directories(shop3_same_run PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shop3_same_run PRIVATE sc_shop sc_shop_loader sc_lisp sc_support fmt::fmt)
if(NOT SHOPCHIMP_SHARED_DIR)  # tests/CMakeLists.txt sets it (cache) when tests are built
  set(SHOPCHIMP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")
endif()
target_compile_definitions(shop3_same_run PRIVATE
  SHOPCHIMP_SHARED_DIR="${SHOPCHIMP_SHARED_DIR}"
  SHOPCHIMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shopchimp_warnings(shop3_same_run)
