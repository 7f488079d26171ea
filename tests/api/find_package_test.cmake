# Installs the library component of the build into a scratch prefix, configures and builds
# examples/library against it (a project outside the tree: it knows only find_package), and
# checks that the example's plan of serve-coffee-1 is the expected plan, every one of the
# repeated plans included.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component library)
foreach(f include/shopchimp/shopchimp.hpp lib/cmake/shopchimp/shopchimpConfig.cmake)
  if(NOT EXISTS ${WORK_DIR}/prefix/${f})
    message(FATAL_ERROR "the install tree lacks ${f}")
  endif()
endforeach()
# A sanitized library needs its runtime in the program that loads it.
set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/library -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix ${flags})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

set(restaurant ${SOURCE_DIR}/domains/shop2/restaurant)
run(${WORK_DIR}/build/plan_restaurant ${restaurant}/restaurant.lisp ${restaurant}/serve-coffee-1.lisp
    ${restaurant}/restaurant.model 50)
file(READ ${restaurant}/expected/serve-coffee-1.plan expected)
string(FIND "${output}" "${expected}" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "the example's plan is not expected/serve-coffee-1.plan:\n${output}")
endif()
if(NOT output MATCHES "repeated: 50 plans, 50 the same as the first")
  message(FATAL_ERROR "repeated planning gave other plans:\n${output}")
endif()
if(NOT output MATCHES "makespan: serial [0-9]+ s, post-pass [0-9]+ s")
  message(FATAL_ERROR "no post-pass line:\n${output}")
endif()
message(STATUS "${output}")
