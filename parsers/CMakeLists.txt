# One library per input language, so that a planner links only the reader it reads with.
# The Lisp s-expression reader (SHOP domains and problems): builds Lisp values, runs nothing.
shopchimp_library(sc_lisp_reader lisp_number.cpp lisp_reader.cpp)
target_link_libraries(sc_lisp_reader PUBLIC sc_lisp_values sc_support Boost::headers fmt::fmt)

# The CHIMP .ddl/.pdl reader: knows no Lisp.
shopchimp_library(sc_chimp_reader chimp/chimp_grammar.cpp)
target_link_libraries(sc_chimp_reader PUBLIC sc_support Boost::headers fmt::fmt)

# The HDDL reader: an s-expression reader of its own, knows no Lisp.
shopchimp_library(sc_hddl_reader hddl/sexpr.cpp hddl/reader.cpp)
target_link_libraries(sc_hddl_reader PUBLIC sc_support fmt::fmt)

# Every reader, for targets that read all three languages.
add_library(sc_parsers INTERFACE)
target_link_libraries(sc_parsers INTERFACE sc_lisp_reader sc_chimp_reader sc_hddl_reader)
