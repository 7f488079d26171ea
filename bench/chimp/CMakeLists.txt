# CHIMP search against the Java original's recorded times (../shared/oracle/chimp/results.tsv).
add_executable(chimp_search_bench chimp_search_bench.cpp oracle_rows.cpp)
target_link_libraries(chimp_search_bench PRIVATE sc_chimp benchmark::benchmark)
target_compile_definitions(chimp_search_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(chimp_search_bench)

# CHIMP on the generated RACE campaign, with and without the HTN forward check.
add_executable(race_campaign_bench race_campaign_bench.cpp)
target_link_libraries(race_campaign_bench PRIVATE sc_chimp sc_generators benchmark::benchmark)
target_compile_definitions(race_campaign_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(race_campaign_bench)

# CHIMP on translations of the legacy RACE domain (the chimp-translated pipeline's search).
add_executable(translated_race_bench translated_race_bench.cpp)
target_link_libraries(translated_race_bench PRIVATE sc_chimp sc_translators sc_shop_loader sc_lisp benchmark::benchmark)
target_compile_definitions(translated_race_bench PRIVATE SHOPCHIMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
shopchimp_warnings(translated_race_bench)
