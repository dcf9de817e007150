find_package(GTest REQUIRED)
include(GoogleTest)

add_library(asmplan_test_support STATIC support/TestProducts.cpp support/BruteForce.cpp support/BruteSchedule.cpp)
target_link_libraries(asmplan_test_support PUBLIC asmplan::core GTest::gtest)
target_compile_definitions(asmplan_test_support PUBLIC ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The tests' own sources are checks, not the product: in a Release build they
# compile at -Og instead of -O3, which takes half the time (a clean build of
# everything is timed, docs/architecture.md), while the core, the commands
# and the brute forces of asmplan_test_support they run keep -O3. The
# sanitized build gives them -Og too (ASMPLAN_GLUE_OPT, CMakeLists.txt).
set(ASMPLAN_TEST_OPT ${ASMPLAN_GLUE_OPT} $<$<CONFIG:Release>:-Og>)

# The commands the tests run share one cache of blocking relations, in the
# build (app/CommandCache.hpp): a user's own cache is neither read nor
# written, and each product's relation is computed once per build.
set(ASMPLAN_TEST_ENVIRONMENT "ASMPLAN_CACHE=${CMAKE_BINARY_DIR}/test-cache")

# Core tests: no GL, no binaries; the sanitizer build runs these (label core).
add_executable(asmplan_core_tests
  core/AndOrGraphTest.cpp
  core/BatchListTest.cpp
  core/BatchResultsTest.cpp
  core/BlockingCacheTest.cpp
  core/ClusterProposalTest.cpp
  core/HierarchyTest.cpp
  core/ImportedPlanningTest.cpp
  core/InterferenceTest.cpp
  core/InterlockTest.cpp
  core/GreedyDisassemblyTest.cpp
  core/CountsTest.cpp
  core/DirectionalBlockingTest.cpp
  core/FrameTreeTest.cpp
  core/ImportTest.cpp
  core/LargeArrayTest.cpp
  core/MeshLoaderTest.cpp
  core/PlainObjTest.cpp
  core/MobilityTest.cpp
  core/PaperTablesTest.cpp
  core/PartSetTest.cpp
  core/RemedyTest.cpp
  core/ParallelBuildTest.cpp
  core/PlanJsonTest.cpp
  core/PlanSearchTest.cpp
  core/ScheduleTest.cpp
  core/RepresentationComparisonTest.cpp
  core/ProductLoaderTest.cpp
  core/StepMotionsTest.cpp
  core/StoryCaptionTest.cpp
  core/StoryboardTest.cpp
  core/RealPlansTest.cpp
  core/StabilityTest.cpp
  core/SyntheticTest.cpp
)
target_link_libraries(asmplan_core_tests PRIVATE asmplan_test_support GTest::gtest_main)
target_compile_options(asmplan_core_tests PRIVATE ${ASMPLAN_TEST_OPT})
gtest_discover_tests(asmplan_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# The stage folders' include rule (docs/architecture.md).
string(REPLACE ";" "," core_stages "${ASMPLAN_CORE_STAGES}")  # a list would split the argument
string(REPLACE ";" "," render_stages "${ASMPLAN_RENDER_STAGES}")
add_test(NAME StageOrder COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         "-DCORE_STAGES=${core_stages}" "-DRENDER_STAGES=${render_stages}"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/StageOrder.cmake)
set_tests_properties(StageOrder PROPERTIES LABELS core)

# The installed package, used as a user's project would (find_package and
# pkg-config): tests/cmake_export.
# A sanitized build's libraries need the sanitizers' runtime in the program too.
set(consumer_flags "")
if(ASMPLAN_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME ConsumerOfTheInstalledPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} "${consumer_flags}")
set_tests_properties(ConsumerOfTheInstalledPackage PROPERTIES LABELS app COST 21)  # seconds: tests/TestCosts.cmake

# The Slurm scripts of examples/slurm on a one-node Slurm the test starts
# (skipped without Debian's slurm-wlm, or when not root): tests/slurm.
add_test(NAME SlurmJobArray COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run.sh $<TARGET_FILE:asmplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmJobArray PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)

# Each test is a process of its binary, which loads every shared library the
# binary links: under the sanitizers, 70 ms with the core's 16, 175 ms with
# Open CASCADE's too, 375 ms with the renderer's (OSMesa, LLVM, libav, ...).
# So each binary links only what its tests call in the process: the CAD
# reader's tests have their own, the render commands' tests (which read the
# PNGs back) are with the renderer's.

# The STEP and IGES reader through Open CASCADE, and the committed STEP
# assemblies (label cad).
add_executable(asmplan_cad_tests core/CadAssemblyTest.cpp assets/StepProductsTest.cpp)
target_link_libraries(asmplan_cad_tests PRIVATE asmplan_test_support asmplan::cad GTest::gtest_main)
target_compile_options(asmplan_cad_tests PRIVATE ${ASMPLAN_TEST_OPT})
target_compile_definitions(asmplan_cad_tests PRIVATE ASMPLAN_MAKE_STEP="$<TARGET_FILE:asmplan-make-step>")
add_dependencies(asmplan_cad_tests asmplan-make-step)
gtest_discover_tests(asmplan_cad_tests PROPERTIES LABELS cad DISCOVERY_TIMEOUT 60)

# Tests of the executables and the committed assets.
add_executable(asmplan_app_tests app/CliTest.cpp app/CacheCliTest.cpp app/HugePagesTest.cpp app/CliConventionsTest.cpp app/PaperReportTest.cpp app/ClusterCliTest.cpp app/ErrorCatalogueTest.cpp app/ReproducibleOutputTest.cpp app/InterruptTest.cpp app/BatchCliTest.cpp app/DocsTest.cpp assets/SimpleProductMeshesTest.cpp assets/BoltedPlatesTest.cpp)
target_link_libraries(asmplan_app_tests PRIVATE asmplan_test_support GTest::gtest_main)
target_compile_options(asmplan_app_tests PRIVATE ${ASMPLAN_TEST_OPT})
target_compile_definitions(asmplan_app_tests PRIVATE
  ASMPLAN_BINARY="$<TARGET_FILE:asmplan>" ASMPLAN_MAKE_SIMPLE="$<TARGET_FILE:asmplan-make-simple>"
  ASMPLAN_MAKE_STEP="$<TARGET_FILE:asmplan-make-step>" ASMPLAN_MAKE_BOLTED="$<TARGET_FILE:asmplan-make-bolted>")
add_dependencies(asmplan_app_tests asmplan asmplan_manual asmplan-make-simple asmplan-make-step asmplan-make-bolted)
gtest_discover_tests(asmplan_app_tests PROPERTIES LABELS app ENVIRONMENT "${ASMPLAN_TEST_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)

# Renderer tests: headless GL on OSMesa (label gl), golden images in tests/golden.
pkg_check_modules(LIBAV_TESTS REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(asmplan_render_tests render/GoldenTest.cpp render/SceneGoldenTest.cpp render/LayoutCrossingsTest.cpp render/AnimationTest.cpp render/ViewerTest.cpp render/PaperFiguresTest.cpp app/RenderCliTest.cpp support/GoldenImage.cpp)
target_link_libraries(asmplan_render_tests PRIVATE asmplan_test_support asmplan_app_full PkgConfig::LIBAV_TESTS GTest::gtest_main)
target_compile_options(asmplan_render_tests PRIVATE ${ASMPLAN_TEST_OPT})
target_compile_definitions(asmplan_render_tests PRIVATE ASMPLAN_BINARY="$<TARGET_FILE:asmplan>")
add_dependencies(asmplan_render_tests asmplan)
gtest_discover_tests(asmplan_render_tests PROPERTIES LABELS gl ENVIRONMENT "${ASMPLAN_TEST_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)
# The longest tests first (read by CTest after the discovered ones).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/TestCosts.cmake)

# The fuzz targets' seeds and every input a fuzzing run ever crashed on,
# replayed without libFuzzer (label core: the sanitizer build runs them too).
set(ASMPLAN_FUZZ_TARGETS ProductLoader:product Syntax:syntax ViewerScript:script MeshImport:mesh)
add_custom_target(asmplan_core_checks)
add_dependencies(asmplan_core_checks asmplan_core_tests)
foreach(pair ${ASMPLAN_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 target)
  list(GET parts 1 name)
  add_executable(asmplan_fuzz_replay_${name} fuzz/Fuzz${target}.cpp fuzz/ReplayMain.cpp)
  target_link_libraries(asmplan_fuzz_replay_${name} PRIVATE asmplan::core)
  add_dependencies(asmplan_core_checks asmplan_fuzz_replay_${name})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${name})
  endif()
  add_test(NAME FuzzReplay.${name} COMMAND asmplan_fuzz_replay_${name} ${inputs})
  set_tests_properties(FuzzReplay.${name} PROPERTIES LABELS core ENVIRONMENT
                       LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0)
endforeach()
target_sources(asmplan_fuzz_replay_script PRIVATE ${PROJECT_SOURCE_DIR}/app/ViewerScript.cpp)

# The library scripts/valgrind preloads (see the source); built on request.
add_library(asmplan_valgrind_shim SHARED EXCLUDE_FROM_ALL valgrind/HwyTimerShim.cpp)
target_link_options(asmplan_valgrind_shim PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/valgrind/hwy.map")

# The Python module's tests (tests/python, pytest), with the module from
# the build tree. In the sanitized build the interpreter is not
# instrumented: the sanitizers' runtimes are preloaded into it, and leak
# checking is off (Python frees little at exit).
if(ASMPLAN_PYTHON)
  set(python_test_environment "PYTHONPATH=${CMAKE_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1
      "ASMPLAN_BINARY=$<TARGET_FILE:asmplan>" "ASMPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${ASMPLAN_TEST_ENVIRONMENT})
  if(ASMPLAN_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime}:${ubsan_runtime}" ASMPLAN_SANITIZED=1
         "ASAN_OPTIONS=detect_leaks=0:intercept_tls_get_addr=0")
  endif()
  # One ctest test a pytest file, so that ctest -j runs them side by side.
  file(GLOB python_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    string(REGEX REPLACE "^test_(.*)\\.py$" "\\1" name ${file})
    add_test(NAME Python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${name} PROPERTIES LABELS app ENVIRONMENT "${python_test_environment}")
  endforeach()
  add_dependencies(asmplan_app_tests asmplan_python asmplan_python_render asmplan_python_cad)
endif()
