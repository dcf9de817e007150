cmake_minimum_required(VERSION 3.25)
project(asmplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The commands are linked into the modules the asmplan binary loads
# (app/CommandModules.hpp), so every library is position-independent; no
# symbol is interposed, which lets the compiler inline as it would without.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(ASMPLAN_WERROR "Treat warnings as errors" ON)
option(ASMPLAN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ASMPLAN_BENCHMARKS "Build the Google Benchmark binaries under bench/" ON)
option(ASMPLAN_FUZZ "Build only the core and the libFuzzer targets (clang)" OFF)

add_compile_options(-Wall -Wextra -fno-semantic-interposition)
# GCC 12 reports false -Wrestrict errors inside std::string concatenation at
# -O2/-O3 (GCC bug 105651); the warning says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(ASMPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(ASMPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ASMPLAN_SANITIZE)
  add_compile_definitions(ASMPLAN_SANITIZED=1)  # tests/support/TestProducts.hpp: test::sanitized()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Subassemblies are bitsets: a hardware popcount matters on the hot paths.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt ASMPLAN_HAS_POPCNT)
if(ASMPLAN_HAS_POPCNT)
  add_compile_options(-mpopcnt)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 CONFIG QUIET)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)

enable_testing()

add_subdirectory(core)
if(ASMPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(assets)
add_subdirectory(tests)
if(ASMPLAN_BENCHMARKS)
  add_subdirectory(bench)
endif()
