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
option(SHOPCHIMP_STATIC_PROGRAM "Link the shopchimp program as a static PIE, fmt compiled in (docs/hddl.md, Start-up); off with the sanitizers" ON)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/fuzz.cmake)

# The program's start-up (docs/hddl.md, "Start-up"): linked dynamically, every run loads
# libfmt, libstdc++ and libgcc_s and looks up about 2000 symbols, about a quarter of the CPU
# time of planning a small HDDL problem. A static PIE does none of that (and, unlike a plain
# static program, finds exception handlers through its PT_GNU_EH_FRAME table instead of
# sorting every frame description at the first throw). Debian has no static libfmt, so then
# fmt::fmt is support/fmt_library.cpp compiled from the installed headers, for every target.
set(SHOPCHIMP_STATIC_FMT OFF)
if(SHOPCHIMP_STATIC_PROGRAM)
  include(CheckCXXSourceCompiles)
  find_path(SHOPCHIMP_FMT_INCLUDE_DIR fmt/format-inl.h)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static-pie)
  set(CMAKE_REQUIRED_FLAGS -fPIE)
  check_cxx_source_compiles("#include <iostream>\n#include <thread>\nint main() { std::thread t([] { std::cout << 1; }); t.join(); }"
                            SHOPCHIMP_HAVE_STATIC_PIE)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  unset(CMAKE_REQUIRED_FLAGS)
  if(SHOPCHIMP_SANITIZE OR SHOPCHIMP_TSAN OR SHOPCHIMP_FUZZ)
    message(STATUS "shopchimp: the sanitizers link dynamically: the program is not linked statically")
  elseif(NOT SHOPCHIMP_HAVE_STATIC_PIE OR NOT SHOPCHIMP_FMT_INCLUDE_DIR)
    message(STATUS "shopchimp: no static C and C++ libraries or no fmt headers: the program is linked dynamically")
  else()
    file(STRINGS "${SHOPCHIMP_FMT_INCLUDE_DIR}/fmt/core.h" fmt_version_line REGEX "^#define FMT_VERSION [0-9]+")
    string(REGEX REPLACE "^#define FMT_VERSION ([0-9]+).*" "\\1" fmt_version "${fmt_version_line}")
    if(fmt_version GREATER_EQUAL 90000 AND fmt_version LESS 100000)
      set(SHOPCHIMP_STATIC_FMT ON)
    else()
      message(STATUS "shopchimp: fmt ${fmt_version} is not fmt 9: the program is linked dynamically")
    endif()
  endif()
endif()
if(SHOPCHIMP_STATIC_FMT)
  add_library(sc_fmt STATIC support/fmt_library.cpp)
  # FMT_SHARED as in Debian's fmt::fmt: it only sets the symbols' visibility on Linux, and
  # keeps every other object's compile flags (and so the compiler cache) as they were.
  target_compile_definitions(sc_fmt PUBLIC FMT_SHARED)
  target_include_directories(sc_fmt SYSTEM PUBLIC ${SHOPCHIMP_FMT_INCLUDE_DIR})
  set_target_properties(sc_fmt PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(fmt::fmt ALIAS sc_fmt)
else()
  find_package(fmt REQUIRED)
endif()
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
