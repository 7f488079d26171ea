shopchimp_library(sc_translators pddl_actions.cpp shop_forms.cpp shop_terms.cpp translation_report.cpp domain_analysis.cpp argument_values.cpp clause.cpp
                  condition_compiler.cpp atom_arguments.cpp immediate_tasks.cpp lisp_tests.cpp negate_at_most_one.cpp first_binding.cpp chimp_writer.cpp resource_lines.cpp shop_to_chimp.cpp plan_mapping.cpp)
target_link_libraries(sc_translators PUBLIC sc_shop_model sc_lisp sc_plan sc_support fmt::fmt)
