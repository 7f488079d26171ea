# SHOPCHIMP_FUZZ=ON (with clang, in a build directory of its own): every library is
# instrumented for libFuzzer and ASan+UBSan, and fuzz/ builds one fuzz target per reader.
if(SHOPCHIMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHOPCHIMP_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
