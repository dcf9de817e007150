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
option(ASMPLAN_RENDER "Build the renderer (render/): diagrams, animations, the viewer" ON)
option(ASMPLAN_APP "Build the asmplan command (needs ASMPLAN_RENDER)" ON)
option(ASMPLAN_TESTS "Build the tests (needs ASMPLAN_APP)" ON)
option(ASMPLAN_BENCHMARKS "Build the Google Benchmark binaries under bench/ (needs ASMPLAN_APP)" ON)
option(ASMPLAN_PYTHON "Build the Python module asmplan (pybind11; needs ASMPLAN_APP)" ON)
option(ASMPLAN_FUZZ "Build only the core and the libFuzzer targets (clang)" OFF)
# Unity build: each target's sources compiled eight to a translation unit, so
# that the heavy headers (Eigen, CLI11, nlohmann-json, Boost.Multiprecision,
# GoogleTest) are parsed, and their inline functions compiled, once per eight
# files instead of once per file: a clean build takes half the time. The
# names a source file keeps to itself (anonymous namespace, static) must then
# differ from those of the other files of its target. Turn it off
# (-DASMPLAN_UNITY_BUILD=OFF) when editing one file again and again: a change
# then recompiles that file alone.
option(ASMPLAN_UNITY_BUILD "Compile each target's sources in batches of eight" ON)
set(CMAKE_UNITY_BUILD ${ASMPLAN_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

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
  # No redzones around global variables: GCC gives every one of UBSan's
  # check descriptors (source locations, type names; hundreds of thousands)
  # one, and registers each at start. A module's data was 24 MB, and every
  # process of the suite took 170 ms to start (--version), where it now takes
  # 90: half a minute of the CI run. Overflows of our global arrays are still
  # caught by UBSan's bounds check, and heap and stack ones by ASan.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(--param=asan-globals=0)
  endif()
  add_link_options(-fsanitize=address,undefined)
  # The glue, the commands of app/ and the tests' own sources, with -Og: the
  # optimisations that cost little compile time, a third less than -O1's
  # for them (a minute of the CI run, which builds this way). The code that
  # computes (core, render, the tests' brute forces) keeps its -O1.
  set(ASMPLAN_GLUE_OPT -Og)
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
if(ASMPLAN_PYTHON AND NOT ASMPLAN_FUZZ)
  # Debian's python3 (/usr/bin/python3), whose pybind11, NumPy and pytest
  # packages scripts/install-deps installs, not another python3 earlier on
  # the PATH (pyenv's, say); -DPython_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

enable_testing()
include(GNUInstallDirs)

# The stage folders, in order: each includes only its own and earlier ones
# (docs/architecture.md; checked by the test StageOrder).
set(ASMPLAN_CORE_STAGES support mesh model feasibility graph counting search scheduling animation io batch)
set(ASMPLAN_RENDER_STAGES gl picture diagram viewer video)

add_subdirectory(core)
if(ASMPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
if(ASMPLAN_RENDER)
  add_subdirectory(render)
endif()
if(ASMPLAN_RENDER AND ASMPLAN_APP)
  add_subdirectory(app)
  add_subdirectory(assets)
  if(ASMPLAN_TESTS)
    add_subdirectory(tests)
  endif()
  if(ASMPLAN_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()

# The installed package: the libraries as asmplan::core, asmplan::cad and
# asmplan::render (find_package(asmplan)), the core in asmplan.pc, the
# headers as <asmplan/core/...> and <asmplan/render/...>, the asmplan
# command with its modules, manual page and bash completion.
include(CMakePackageConfigHelpers)
set(ASMPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/asmplan)
set(asmplan_libraries asmplan_core asmplan_cad asmplan_occt)
install(DIRECTORY core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asmplan/core FILES_MATCHING PATTERN "*.hpp")
if(ASMPLAN_RENDER)
  list(APPEND asmplan_libraries asmplan_render)
  install(DIRECTORY render/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asmplan/render FILES_MATCHING PATTERN "*.hpp")
endif()
install(TARGETS ${asmplan_libraries} EXPORT asmplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT asmplanTargets NAMESPACE asmplan:: DESTINATION ${ASMPLAN_CMAKE_DIR})
file(CONFIGURE OUTPUT asmplanConfig.cmake @ONLY CONTENT [=[
# asmplan's package: find_package(asmplan) gives asmplan::core (planning),
# asmplan::cad (STEP and IGES, Open CASCADE) and, when built, asmplan::render.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(nlohmann_json 3.11)
find_dependency(Boost 1.74)
find_dependency(assimp)
find_dependency(Threads)
find_dependency(PkgConfig)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
get_directory_property(asmplan_definitions COMPILE_DEFINITIONS)
find_dependency(OpenCASCADE CONFIG)
set_directory_properties(PROPERTIES COMPILE_DEFINITIONS "${asmplan_definitions}")
if(@ASMPLAN_RENDER@)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(OSG REQUIRED IMPORTED_TARGET openscenegraph-osgViewer openscenegraph-osgText openscenegraph-osgGA
                    openscenegraph-osgDB openscenegraph-osgUtil openscenegraph-osg)
  pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
  pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11 xtst)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/asmplanTargets.cmake)
]=])
write_basic_package_version_file(asmplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/asmplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/asmplanConfigVersion.cmake
        DESTINATION ${ASMPLAN_CMAKE_DIR})
# pkg-config: the core (static), with what it links (FCL and assimp by
# their libraries: fcl.pc's cflags force -std=c++11); relocatable (the prefix
# is found from the file's own place, as cmake --install --prefix may move it).
file(RELATIVE_PATH asmplan_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
file(CONFIGURE OUTPUT asmplan.pc @ONLY CONTENT [=[
prefix=${pcfiledir}/@asmplan_pc_to_prefix@
includedir=${prefix}/@CMAKE_INSTALL_INCLUDEDIR@
libdir=${prefix}/@CMAKE_INSTALL_LIBDIR@

Name: asmplan
Description: AND/OR graphs of assembly plans: exact counts and searches (the core library)
Version: @PROJECT_VERSION@
Requires: eigen3 nlohmann_json
Cflags: -I${includedir} -I${includedir}/asmplan
Libs: -L${libdir} -lasmplan_core -lfcl -lccd -loctomap -loctomath -lassimp -pthread
]=])
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/asmplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
