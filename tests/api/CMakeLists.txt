# The library API through its public headers and shared library only.
shopchimp_test(api_test api_test.cpp sessions_threads_test.cpp chimp_threads_test.cpp)
target_link_libraries(api_test PRIVATE shopchimp::shopchimp pthread)

# `cmake --install` of the library, then examples/library built against the install tree
# with find_package(shopchimp) and run on a restaurant problem (tests/api/find_package_test.cmake).
add_test(NAME api_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${SHOPCHIMP_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.cmake)
set_tests_properties(api_find_package PROPERTIES TIMEOUT 600)

# Replanning in one process through the library API: every plan must equal the CLI's and the
# resident set must not grow (printed after the first round, at the middle, at the end). It plans
# 40000 restaurant problems and 2000 of each RACE problem (fewer hide a leak of 170 bytes a plan
# in malloc's slack); the measured runs (docs/library.md)
# give 100000 and 10000.
add_executable(api_repeated_planning repeated_planning.cpp)
target_link_libraries(api_repeated_planning PRIVATE shopchimp::shopchimp)
shopchimp_warnings(api_repeated_planning)
add_test(NAME api_repeated_planning
  COMMAND api_repeated_planning $<TARGET_FILE:shopchimp> ${PROJECT_SOURCE_DIR} ${SHOPCHIMP_SHARED_DIR} 40000 2000)
set_tests_properties(api_repeated_planning PROPERTIES TIMEOUT 600)

# What loading input costs a long-running process: 2000 sessions each load a generated domain
# (every name new, or the same domain again), plan it and are dropped, with their sources
# forgotten; the process-wide symbol table keeps each new name and the loader's generated
# method names (docs/library.md). Fails when a plan is wrong, a load adds other names to the
# symbol table, or malloc's bytes in use grow by more than the symbol table's share.
add_executable(api_symbol_growth symbol_growth.cpp)
target_link_libraries(api_symbol_growth PRIVATE sc_api)
target_include_directories(api_symbol_growth PRIVATE ${PROJECT_SOURCE_DIR})
shopchimp_warnings(api_symbol_growth)
add_test(NAME api_symbol_growth COMMAND api_symbol_growth 2000 --forget-sources)
add_test(NAME api_symbol_growth_same_domain COMMAND api_symbol_growth 2000 --forget-sources --same-domain)
# The same with every session in a lisp::Context of its own: nothing stays.
add_test(NAME api_symbol_growth_contexts COMMAND api_symbol_growth 2000 --contexts)
