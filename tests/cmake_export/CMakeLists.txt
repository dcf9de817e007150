# A consumer of the installed package, as a user's project would be:
#   cmake -S tests/cmake_export -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
cmake_minimum_required(VERSION 3.25)
project(asmplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(asmplan 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE asmplan::core)
