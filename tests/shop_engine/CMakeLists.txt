shopchimp_test(shop_engine_test search_order_test.cpp prover_order_test.cpp modes_test.cpp effects_test.cpp
               goal_lists_test.cpp repeated_planning_test.cpp state_test.cpp checkpoint_test.cpp shared_domain_test.cpp test_support.cpp)
target_link_libraries(shop_engine_test PRIVATE sc_shop sc_shop_loader sc_parsers sc_lisp)
shopchimp_test(shop_threads_test planner_threads_test.cpp test_support.cpp)
target_link_libraries(shop_threads_test PRIVATE sc_shop sc_shop_loader sc_parsers sc_lisp)
