shopchimp_test(generators_test
  dwr_generator_test.cpp
  race_generator_test.cpp
  solvable_test.cpp
)
target_link_libraries(generators_test PRIVATE sc_generators)
target_include_directories(generators_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(generators_test shopchimp)
