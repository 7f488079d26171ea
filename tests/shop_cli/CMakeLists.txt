shopchimp_test(shop_cli_test error_corpus_test.cpp exception_exit_test.cpp limits_test.cpp output_file_test.cpp reliability_test.cpp startup_test.cpp)
add_dependencies(shop_cli_test shopchimp)
target_link_libraries(shop_cli_test PRIVATE sc_cli_exit)
target_compile_definitions(shop_cli_test PRIVATE SHOPCHIMP_STATIC_PROGRAM_LINKED=$<BOOL:${SHOPCHIMP_STATIC_FMT}>)
