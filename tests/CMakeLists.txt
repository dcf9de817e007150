find_package(GTest REQUIRED)
include(GoogleTest)

add_library(asmplan_test_support STATIC support/TestProducts.cpp support/BruteForce.cpp)
target_link_libraries(asmplan_test_support PUBLIC asmplan::core GTest::gtest)
target_compile_definitions(asmplan_test_support PUBLIC ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Core tests: no GL, no binaries; the sanitizer build runs these (label core).
add_executable(asmplan_core_tests
  core/AndOrGraphTest.cpp
  core/ClusterProposalTest.cpp
  core/HierarchyTest.cpp
  core/CountsTest.cpp
  core/DirectionalBlockingTest.cpp
  core/ImportTest.cpp
  core/LargeArrayTest.cpp
  core/MeshLoaderTest.cpp
  core/MobilityTest.cpp
  core/PartSetTest.cpp
  core/PlanSearchTest.cpp
  core/ScheduleTest.cpp
  core/ProductLoaderTest.cpp
  core/StoryboardTest.cpp
  core/SyntheticTest.cpp
)
target_link_libraries(asmplan_core_tests PRIVATE asmplan_test_support PkgConfig::FCL GTest::gtest_main)
gtest_discover_tests(asmplan_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# Tests of the executables and the committed assets.
add_executable(asmplan_app_tests app/CliTest.cpp app/ClusterCliTest.cpp app/ReproducibleOutputTest.cpp app/InterruptTest.cpp app/DocsTest.cpp app/RenderCliTest.cpp assets/SimpleProductMeshesTest.cpp)
target_link_libraries(asmplan_app_tests PRIVATE asmplan_test_support asmplan::render GTest::gtest_main)
target_compile_definitions(asmplan_app_tests PRIVATE
  ASMPLAN_BINARY="$<TARGET_FILE:asmplan>" ASMPLAN_MAKE_SIMPLE="$<TARGET_FILE:asmplan-make-simple>")
add_dependencies(asmplan_app_tests asmplan asmplan-make-simple)
gtest_discover_tests(asmplan_app_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)

# Renderer tests: headless GL on OSMesa (label gl), golden images in tests/golden.
pkg_check_modules(LIBAV_TESTS REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(asmplan_render_tests render/GoldenTest.cpp render/AnimationTest.cpp render/ViewerTest.cpp support/GoldenImage.cpp)
target_link_libraries(asmplan_render_tests PRIVATE asmplan_test_support asmplan_app PkgConfig::LIBAV_TESTS GTest::gtest_main)
target_compile_definitions(asmplan_render_tests PRIVATE ASMPLAN_BINARY="$<TARGET_FILE:asmplan>")
add_dependencies(asmplan_render_tests asmplan)
gtest_discover_tests(asmplan_render_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
