# Every target of the project compiles with warnings as errors.
function(shopchimp_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Werror)
endfunction()

# A project library: sources, public include root at the repository top.
function(shopchimp_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  shopchimp_warnings(${name})
endfunction()
