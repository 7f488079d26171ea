# The library API through its public headers and shared library only.
shopchimp_test(api_test api_test.cpp)
target_link_libraries(api_test PRIVATE shopchimp::shopchimp)

# `cmake --install` of the library, then examples/library built against the install tree
# with find_package(shopchimp) and run on a restaurant problem (tests/api/find_package_test.cmake).
add_test(NAME api_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${SHOPCHIMP_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.cmake)
set_tests_properties(api_find_package PROPERTIES TIMEOUT 600)
