find_package(benchmark REQUIRED)

add_executable(asmplan_bench_graph GraphBench.cpp)
target_link_libraries(asmplan_bench_graph PRIVATE asmplan::core benchmark::benchmark)

add_executable(asmplan_bench_blocking BlockingBench.cpp)
target_link_libraries(asmplan_bench_blocking PRIVATE asmplan::core benchmark::benchmark)
target_compile_definitions(asmplan_bench_blocking PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(asmplan_bench_search SearchBench.cpp)
target_link_libraries(asmplan_bench_search PRIVATE asmplan::core benchmark::benchmark)
target_compile_definitions(asmplan_bench_search PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(asmplan_bench_schedule ScheduleBench.cpp)
target_link_libraries(asmplan_bench_schedule PRIVATE asmplan::core benchmark::benchmark)

add_executable(asmplan_bench_render RenderBench.cpp)
target_link_libraries(asmplan_bench_render PRIVATE asmplan::render benchmark::benchmark)
target_compile_definitions(asmplan_bench_render PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(asmplan_bench_animation AnimationBench.cpp)
target_link_libraries(asmplan_bench_animation PRIVATE asmplan::render benchmark::benchmark)
target_compile_definitions(asmplan_bench_animation PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(asmplan_bench_viewer ViewerBench.cpp)
target_link_libraries(asmplan_bench_viewer PRIVATE asmplan::render benchmark::benchmark)
target_compile_definitions(asmplan_bench_viewer PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(asmplan_bench_import ImportBench.cpp)
target_link_libraries(asmplan_bench_import PRIVATE asmplan::core benchmark::benchmark)
target_compile_definitions(asmplan_bench_import PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The whole asmplan process, as a user runs it (start-up included).
add_executable(asmplan_bench_startup StartupBench.cpp)
target_link_libraries(asmplan_bench_startup PRIVATE benchmark::benchmark)
target_compile_definitions(asmplan_bench_startup PRIVATE
  ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASMPLAN_BINARY="$<TARGET_FILE:asmplan>")
add_dependencies(asmplan_bench_startup asmplan)

# asmplan batch over the real assemblies, with one and two workers.
add_executable(asmplan_bench_batch BatchBench.cpp)
target_link_libraries(asmplan_bench_batch PRIVATE benchmark::benchmark)
target_compile_definitions(asmplan_bench_batch PRIVATE
  ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASMPLAN_BINARY="$<TARGET_FILE:asmplan>")
add_dependencies(asmplan_bench_batch asmplan)
