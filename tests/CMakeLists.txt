include(GoogleTest)
# Each area keeps its tests in its own folder: tests/<area>/CMakeLists.txt.
# SHARED_DIR points at ../shared (oracle data); tests needing it skip when it is absent.
set(SHOPCHIMP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "oracle data folder")
function(shopchimp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHOPCHIMP_SHARED_DIR="${SHOPCHIMP_SHARED_DIR}"
    SHOPCHIMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHOPCHIMP_BINARY="$<TARGET_FILE:shopchimp>")
  shopchimp_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT areas)
foreach(area ${areas})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
