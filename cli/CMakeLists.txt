add_executable(shopchimp
  chimp_command.cpp
  main.cpp
  parallelize_command.cpp
)
target_include_directories(shopchimp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shopchimp PRIVATE sc_chimp sc_support sc_plan CLI11::CLI11 fmt::fmt)
shopchimp_warnings(shopchimp)
