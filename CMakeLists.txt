cmake_minimum_required(VERSION 3.20)
project(shopchimp LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SHOPCHIMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHOPCHIMP_TSAN "Build with ThreadSanitizer (the multi-threaded tests, docs/library.md)" OFF)
option(SHOPCHIMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHOPCHIMP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SHOPCHIMP_PYTHON "Build the Python module (python/; skipped with a message without pybind11)" ON)
option(SHOPCHIMP_FUZZ "Build the libFuzzer targets in fuzz/ (clang; a build directory of its own)" OFF)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/fuzz.cmake)

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(GNUInstallDirs)

# Libraries, bottom-up: each folder is one layer of the architecture.
add_subdirectory(support)      # source files, diagnostics, search limits
add_subdirectory(lisp)         # Lisp values and printer; the evaluator for SHOP's Lisp subset
add_subdirectory(parsers)      # one reader library each: Lisp s-expressions, CHIMP .ddl/.pdl, HDDL
add_subdirectory(plan)         # the one plan model + validation, Gantt, JSON, IPC output
add_subdirectory(shop)         # SHOP2/SHOP3-compatible HTN engine
add_subdirectory(chimp)        # CHIMP hierarchical hybrid meta-CSP planner
add_subdirectory(translators)  # SHOP2 -> CHIMP, plan post-pass
add_subdirectory(generators)   # seeded RACE and DWR problems like the thesis's evaluation
add_subdirectory(evaluation)   # comparison campaigns: resume, shards, reports
add_subdirectory(api)          # the library API (include/shopchimp) and what the program shares with it
add_subdirectory(cli)          # the shopchimp program

if(SHOPCHIMP_FUZZ OR SHOPCHIMP_BUILD_TESTS)
  add_subdirectory(fuzz)           # fuzz inputs for the readers: libFuzzer targets, replayed findings
endif()
if(SHOPCHIMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SHOPCHIMP_PYTHON)
  add_subdirectory(python)     # the Python module over the library API (its tests need enable_testing above)
endif()
if(SHOPCHIMP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
