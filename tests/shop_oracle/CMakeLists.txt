shopchimp_test(shop_oracle_test oracle_test.cpp oracle_rows.cpp)
target_include_directories(shop_oracle_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(shop_oracle_test shopchimp)
