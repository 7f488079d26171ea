# The in-process phases of planning small HDDL problems (read, compile, search, output).
add_executable(hddl_bench hddl_bench.cpp)
target_include_directories(hddl_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hddl_bench PRIVATE sc_shop_hddl sc_hddl_reader sc_shop sc_plan sc_lisp benchmark::benchmark)
target_compile_definitions(hddl_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(hddl_bench)
