# The exception-to-exit-code mapping is a library of its own so that its unit test can call it.
shopchimp_library(sc_cli_exit exception_exit.cpp)
target_link_libraries(sc_cli_exit PUBLIC sc_support CLI11::CLI11 fmt::fmt)

add_executable(shopchimp
  chimp_command.cpp
  chimp_options.cpp
  common_options.cpp
  compare_command.cpp
  compare_pipelines.cpp
  generate_command.cpp
  hddl_input.cpp
  main.cpp
  parallelize_command.cpp
  shop_command.cpp
  shop_output.cpp
  translate_command.cpp
  validate_command.cpp
)
target_include_directories(shopchimp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shopchimp PRIVATE sc_cli_exit sc_api sc_shop sc_shop_hddl sc_shop_causal sc_shop_loader sc_lisp sc_parsers sc_chimp sc_support sc_plan sc_translators sc_evaluation sc_generators CLI11::CLI11 fmt::fmt)
shopchimp_warnings(shopchimp)
if(SHOPCHIMP_STATIC_FMT)
  set_target_properties(shopchimp PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_options(shopchimp PRIVATE -static-pie)
endif()
install(TARGETS shopchimp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT program)
