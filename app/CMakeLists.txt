# The commands, in two static libraries: asmplan_app (every command that draws
# nothing and reads meshes only) and asmplan_app_full (the commands that draw,
# and what they share). The asmplan binary itself holds none of them: it loads
# the module its command needs (app/CommandModules.hpp), so that count, plan
# and the others start without the renderer's two hundred shared libraries.
add_library(asmplan_app STATIC
  AverageText.cpp
  BatchCommand.cpp
  BatchPipeline.cpp
  BlockingCommand.cpp
  BuildMessage.cpp
  ChildProcess.cpp
  ClusterCommand.cpp
  CommandCache.cpp
  CommandLine.cpp
  CommandLineModel.cpp
  CompletionCommand.cpp
  CountCommand.cpp
  ExplainCommand.cpp
  GraphCommand.cpp
  ImportCommand.cpp
  ManualCommand.cpp
  GraphSession.cpp
  NumberCheck.cpp
  OutputTarget.cpp
  PlanCommand.cpp
  PartsCommand.cpp
  PlanSelection.cpp
  ProductArgument.cpp
  RemedyWording.cpp
  ScheduleCommand.cpp
  StopSignal.cpp
  ThreadCount.cpp
  UnknownOption.cpp
  WrapText.cpp
)
target_include_directories(asmplan_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(asmplan_app PUBLIC ASMPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(asmplan_app PUBLIC asmplan::core)
if(TARGET CLI11::CLI11)
  target_link_libraries(asmplan_app PUBLIC CLI11::CLI11)
endif()

add_library(asmplan_app_full STATIC
  AnimateCommand.cpp
  AnimationRequest.cpp
  BatchPlot.cpp
  DiagramRequest.cpp
  PaperReport.cpp
  RenderCommand.cpp
  ReproduceCommand.cpp
  Scenes.cpp
  ScheduleChart.cpp
  ViewCommand.cpp
  ViewerScript.cpp
  ViewerSession.cpp
)
target_link_libraries(asmplan_app_full PUBLIC asmplan_app asmplan::render PRIVATE asmplan::cad)
target_compile_options(asmplan_app PRIVATE ${ASMPLAN_GLUE_OPT})  # -Og in the sanitized build (CMakeLists.txt)
target_compile_options(asmplan_app_full PRIVATE ${ASMPLAN_GLUE_OPT})

# The two modules: each a whole command line (its own copy of the core),
# exporting only asmplan_main; the static libraries' symbols stay inside, and
# the module's own references bind to itself.
set(ASMPLAN_MODULE_DIR ${CMAKE_BINARY_DIR}/lib/asmplan)
foreach(module plan full assimp fcl)
  add_library(asmplan_module_${module} MODULE)
  set_target_properties(asmplan_module_${module} PROPERTIES
    OUTPUT_NAME asmplan-${module} PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${ASMPLAN_MODULE_DIR})
  target_link_options(asmplan_module_${module} PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic -Wl,--no-undefined)
endforeach()
# The command modules read meshes through assimp only at the first file that
# needs it, and query FCL only at the first collision query, from modules of
# their own (app/AssimpOnDemand.cpp, app/FclOnDemand.cpp); --as-needed keeps
# libassimp and libfcl, which the core's static library brings to the link
# line, out of their dependencies.
# (Objects, not an archive: their definitions must replace the core's.)
add_library(asmplan_on_demand OBJECT AssimpOnDemand.cpp FclOnDemand.cpp ModuleBeside.cpp)
set_target_properties(asmplan_on_demand PROPERTIES UNITY_BUILD OFF)
target_link_libraries(asmplan_on_demand PRIVATE asmplan::core)
foreach(module plan full)
  target_sources(asmplan_module_${module} PRIVATE $<TARGET_OBJECTS:asmplan_on_demand>)
  target_link_options(asmplan_module_${module} PRIVATE -Wl,--as-needed)
  target_link_libraries(asmplan_module_${module} PRIVATE ${CMAKE_DL_LIBS})
endforeach()
target_sources(asmplan_module_assimp PRIVATE AssimpModule.cpp)
target_link_libraries(asmplan_module_assimp PRIVATE asmplan::core)
target_sources(asmplan_module_fcl PRIVATE FclModule.cpp)
target_link_libraries(asmplan_module_fcl PRIVATE asmplan::core)
target_sources(asmplan_module_plan PRIVATE PlanningModule.cpp)
target_link_libraries(asmplan_module_plan PRIVATE asmplan_app)
target_sources(asmplan_module_full PRIVATE FullModule.cpp)
target_link_libraries(asmplan_module_full PRIVATE asmplan_app_full asmplan::cad)
# libOSMesa first among the module's libraries, as render/ asks: GL symbols
# must resolve to Mesa, not to glvnd's libGL that OSG and Open CASCADE bring
# (else glGetStringi is libGL's, and returns null). Link options come before
# the libraries on the command line.
target_link_options(asmplan_module_full PRIVATE "LINKER:--push-state,--no-as-needed" -lOSMesa "LINKER:--pop-state")

add_executable(asmplan main.cpp)
target_include_directories(asmplan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(asmplan asmplan_module_plan asmplan_module_full asmplan_module_assimp asmplan_module_fcl)
# The manual page and the bash completion, generated from the parser:
# build/share/man/man1/asmplan.1 and build/share/bash-completion/completions/asmplan.
set(ASMPLAN_SHARE ${CMAKE_BINARY_DIR}/share)
add_custom_command(
  OUTPUT ${ASMPLAN_SHARE}/man/man1/asmplan.1 ${ASMPLAN_SHARE}/bash-completion/completions/asmplan
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASMPLAN_SHARE}/man/man1 ${ASMPLAN_SHARE}/bash-completion/completions
  COMMAND $<TARGET_FILE:asmplan> man > ${ASMPLAN_SHARE}/man/man1/asmplan.1
  COMMAND $<TARGET_FILE:asmplan> completion bash > ${ASMPLAN_SHARE}/bash-completion/completions/asmplan
  DEPENDS asmplan asmplan_module_plan asmplan_module_full
  VERBATIM)
add_custom_target(asmplan_manual ALL
  DEPENDS ${ASMPLAN_SHARE}/man/man1/asmplan.1 ${ASMPLAN_SHARE}/bash-completion/completions/asmplan)

# Installed: bin/asmplan and its modules in lib/asmplan (where it looks for
# them, app/CommandModules.hpp), the manual page and the completion.
install(TARGETS asmplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS asmplan_module_plan asmplan_module_full asmplan_module_assimp asmplan_module_fcl
        LIBRARY DESTINATION lib/asmplan)
install(FILES ${ASMPLAN_SHARE}/man/man1/asmplan.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${ASMPLAN_SHARE}/bash-completion/completions/asmplan
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

if(ASMPLAN_PYTHON)
  add_subdirectory(python)
endif()
