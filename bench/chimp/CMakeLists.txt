# CHIMP search against the Java original's recorded times (../shared/oracle/chimp/results.tsv).
add_executable(chimp_search_bench chimp_search_bench.cpp oracle_rows.cpp)
target_link_libraries(chimp_search_bench PRIVATE sc_chimp benchmark::benchmark)
target_compile_definitions(chimp_search_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(chimp_search_bench)
