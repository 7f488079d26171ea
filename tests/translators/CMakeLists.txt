shopchimp_test(translator_tests shop_to_chimp_test.cpp constructs_test.cpp soundness_test.cpp race_test.cpp model_lines_test.cpp
                translation_harness.cpp oracle_domains_test.cpp listed_order_test.cpp exact_choices_test.cpp atom_arguments_test.cpp immediate_tasks_test.cpp mapped_resources_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/shop_oracle/oracle_rows.cpp)
target_link_libraries(translator_tests PRIVATE sc_translators sc_shop sc_shop_loader sc_chimp sc_lisp sc_parsers sc_plan sc_generators sc_api)
