# What one fuzz input runs through, built in every tree: the libFuzzer targets call it, and
# tests/fuzz_regression replays every saved finding through it (so the suite, optimised and
# under ASan+UBSan, runs the regression corpus). See docs/fuzzing.md.
add_library(sc_fuzz_inputs STATIC shop_loader_input.cpp chimp_reader_input.cpp)
target_link_libraries(sc_fuzz_inputs PUBLIC sc_shop_loader sc_shop sc_parsers sc_lisp sc_chimp sc_support)
shopchimp_warnings(sc_fuzz_inputs)

# One libFuzzer target per reader (SHOPCHIMP_FUZZ, clang).
if(SHOPCHIMP_FUZZ)
  function(shopchimp_fuzz_target name)
    add_executable(${name} ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE sc_fuzz_inputs)
    shopchimp_warnings(${name})
  endfunction()
  shopchimp_fuzz_target(fuzz_shop_loader shop_loader_fuzz.cpp)
  shopchimp_fuzz_target(fuzz_chimp_reader chimp_reader_fuzz.cpp)
endif()
