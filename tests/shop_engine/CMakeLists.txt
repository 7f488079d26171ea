shopchimp_test(shop_engine_test search_order_test.cpp prover_order_test.cpp modes_test.cpp effects_test.cpp
               goal_lists_test.cpp repeated_planning_test.cpp state_test.cpp checkpoint_test.cpp shared_domain_test.cpp test_support.cpp)
target_link_libraries(shop_engine_test PRIVATE sc_shop sc_shop_loader sc_parsers sc_lisp)
shopchimp_test(shop_threads_test planner_threads_test.cpp lisp_domain_threads_test.cpp test_support.cpp)
target_link_libraries(shop_threads_test PRIVATE sc_shop sc_shop_loader sc_lisp_reader sc_lisp)
# Planner contexts (lisp/context.hpp); a binary of its own, because its first test must be the
# first thing that runs in the process.
shopchimp_test(shop_context_test context_test.cpp)
target_link_libraries(shop_context_test PRIVATE sc_shop sc_shop_loader sc_lisp_reader sc_lisp pthread)
# Throughput of two threads on one shared compiled domain against one thread (a program; the
# tests run it briefly on blocks, RACE and the bundled restaurant domain, docs/library.md has
# the numbers).
add_executable(shop_thread_throughput thread_throughput.cpp)
target_link_libraries(shop_thread_throughput PRIVATE sc_shop sc_shop_loader sc_lisp_reader sc_lisp pthread)
shopchimp_warnings(shop_thread_throughput)
add_test(NAME shop_thread_throughput
  COMMAND shop_thread_throughput 200 ${SHOPCHIMP_SHARED_DIR}/oracle/shop3/blocks/block2.lisp
          ${SHOPCHIMP_SHARED_DIR}/oracle/shop3/blocks/problem100.lisp)
set(race ${SHOPCHIMP_SHARED_DIR}/oracle/shop3/race)
add_test(NAME shop_thread_throughput_race
  COMMAND shop_thread_throughput 300 ${race}/shop2_domain.lisp ${race}/race_problems_expanded.lisp)
set(restaurant ${PROJECT_SOURCE_DIR}/domains/shop2/restaurant)
add_test(NAME shop_thread_throughput_restaurant
  COMMAND shop_thread_throughput 400 ${restaurant}/restaurant.lisp ${restaurant}/world.lisp
          ${restaurant}/serve-coffee-1.lisp ${restaurant}/clear-table-1.lisp ${restaurant}/move-object-1.lisp)
set_tests_properties(shop_thread_throughput shop_thread_throughput_race shop_thread_throughput_restaurant
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
