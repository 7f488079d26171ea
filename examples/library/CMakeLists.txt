# A program outside the shopchimp tree that uses the installed library:
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.20)
project(plan_restaurant LANGUAGES CXX)
find_package(shopchimp 0.1 REQUIRED)
add_executable(plan_restaurant plan_restaurant.cpp)
target_link_libraries(plan_restaurant PRIVATE shopchimp::shopchimp)
