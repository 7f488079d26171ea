# CHIMP links no Lisp: the architecture's promise, checked twice.
# 1. The link closure of sc_chimp, walked over the targets' link libraries at configure time,
#    names none of the Lisp libraries (and does name the CHIMP reader, so the walk works).
# 2. A program linking sc_chimp alone plans a CHIMP problem, and its symbol table holds no
#    symbol of sc::lisp (and does hold sc::chimp ones, so nm read it).
include(${PROJECT_SOURCE_DIR}/cmake/link_closure.cmake)
shopchimp_link_closure(sc_chimp chimp_closure)

shopchimp_test(chimp_only_test chimp_only_test.cpp)
target_link_libraries(chimp_only_test PRIVATE sc_chimp)

add_test(NAME chimp_links_no_lisp
  COMMAND ${CMAKE_COMMAND}
    "-DCLOSURE=${chimp_closure}"
    -DREQUIRED_TARGET=sc_chimp_reader
    "-DFORBIDDEN_TARGETS=sc_lisp;sc_lisp_values;sc_lisp_reader;sc_parsers"
    -DBINARY=$<TARGET_FILE:chimp_only_test>
    -DREQUIRED_SYMBOL=sc::chimp::
    -DFORBIDDEN_SYMBOL=sc::lisp::
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_lisp.cmake)
