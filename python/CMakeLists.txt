# The Python module `shopchimp` over the library API (include/shopchimp), and its pytest
# tests. Without pybind11 (Debian: python3-pybind11) the module is skipped with a message.
if(SHOPCHIMP_SANITIZE)
  # The interpreter is not instrumented: AddressSanitizer's runtime would have to be loaded
  # before it. The sanitized build checks the library through tests/api instead.
  message(STATUS "shopchimp: the Python module is not built with the sanitizers")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # scripts/install-deps.sh installs pybind11 and pytest for Debian's interpreter: prefer it
  # to one that comes first on PATH (a pyenv shim, say) and has neither.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "shopchimp: no pybind11 for Python 3 (install python3-pybind11): the Python module is not built")
  return()
endif()

pybind11_add_module(shopchimp_python module.cpp)
set_target_properties(shopchimp_python PROPERTIES OUTPUT_NAME shopchimp)
target_link_libraries(shopchimp_python PRIVATE shopchimp_lib)
shopchimp_warnings(shopchimp_python)

if(SHOPCHIMP_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "shopchimp: no pytest for ${Python3_EXECUTABLE} (install python3-pytest): the Python tests are not run")
  else()
    add_test(NAME python_api
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_api PROPERTIES
      ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:shopchimp_python>;SHOPCHIMP_ROOT=${PROJECT_SOURCE_DIR};SHOPCHIMP_CLI=$<TARGET_FILE:shopchimp>")
  endif()
endif()
