# What one fuzz input runs through, built in every tree: the libFuzzer targets call it, and
# tests/fuzz_regression replays every saved finding through it (so the suite, optimised and
# under ASan+UBSan, runs the regression corpus). See docs/fuzzing.md.
add_library(sc_fuzz_inputs STATIC shop_loader_input.cpp chimp_reader_input.cpp plan_reader_input.cpp
            execution_model_input.cpp lisp_eval_input.cpp plan_checks.cpp
            fresh_interpreter.cpp)
target_link_libraries(sc_fuzz_inputs PUBLIC sc_shop_loader sc_shop sc_parsers sc_lisp sc_chimp sc_plan sc_support)
shopchimp_warnings(sc_fuzz_inputs)

# One libFuzzer target per entry of inputs.hpp (SHOPCHIMP_FUZZ, clang): fuzz_NAME calls NAME_input.
if(SHOPCHIMP_FUZZ)
  foreach(name shop_loader chimp_reader plan_reader execution_model lisp_eval)
    add_executable(fuzz_${name} fuzz_target.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE SHOPCHIMP_FUZZ_ENTRY=${name}_input)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE sc_fuzz_inputs)
    shopchimp_warnings(fuzz_${name})
  endforeach()
endif()
