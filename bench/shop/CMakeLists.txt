add_executable(shop_bench shop_bench.cpp)
target_link_libraries(shop_bench PRIVATE sc_shop sc_shop_loader sc_lisp benchmark::benchmark)
target_compile_definitions(shop_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(shop_bench)
