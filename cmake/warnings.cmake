# Every target of the project compiles with warnings as errors.
# -Wno-restrict: GCC 12 reports a false -Wrestrict overlap inside std::string's operator+
# at -O2 (GCC bug 105329), on correct code such as `"?" + name`.
function(shopchimp_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  # The fuzz build uses clang, whose warnings differ from the project's GCC: reported only.
  if(NOT SHOPCHIMP_FUZZ)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# A project library: sources, include roots at the repository top and include/ (the public
# headers of the library API, which hold the plan model).
function(shopchimp_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
  # Position-independent, because they are also linked into the shared library of the API
  # (api/) and the Python module; without semantic interposition, so that calls inside a
  # library are inlined as in the executables.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  shopchimp_warnings(${name})
endfunction()
