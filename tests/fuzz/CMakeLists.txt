# libFuzzer targets (clang only): configure with -DASMPLAN_FUZZ=ON and
# CXX=clang++; scripts/fuzz builds them in build-fuzz and runs them over
# their seed corpora in tests/fuzz/corpus.
foreach(target ProductLoader Syntax ViewerScript MeshImport)
  add_executable(asmplan_fuzz_${target} Fuzz${target}.cpp)
  target_link_libraries(asmplan_fuzz_${target} PRIVATE asmplan::core)
  target_link_options(asmplan_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_sources(asmplan_fuzz_ViewerScript PRIVATE ${PROJECT_SOURCE_DIR}/app/ViewerScript.cpp)
