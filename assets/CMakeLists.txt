# Generators of the committed example meshes (developer tools).
add_executable(asmplan-make-simple generators/SimpleProduct.cpp)
target_link_libraries(asmplan-make-simple PRIVATE asmplan::core)
add_executable(asmplan-make-bolted generators/BoltedPlates.cpp)
target_link_libraries(asmplan-make-bolted PRIVATE asmplan::core)
add_executable(asmplan-make-step generators/StepProducts.cpp)
target_link_libraries(asmplan-make-step PRIVATE asmplan::cad asmplan::occt)
