add_library(asmplan_app STATIC
  AnimateCommand.cpp
  AnimationRequest.cpp
  BlockingCommand.cpp
  ClusterCommand.cpp
  CommandLineModel.cpp
  CompletionCommand.cpp
  CountCommand.cpp
  DiagramRequest.cpp
  ExplainCommand.cpp
  GraphCommand.cpp
  ImportCommand.cpp
  ManualCommand.cpp
  GraphSession.cpp
  NumberCheck.cpp
  OutputTarget.cpp
  PlanCommand.cpp
  PaperReport.cpp
  PartsCommand.cpp
  PlanSelection.cpp
  ProductArgument.cpp
  RenderCommand.cpp
  ReproduceCommand.cpp
  ScheduleChart.cpp
  ScheduleCommand.cpp
  StopSignal.cpp
  UnknownOption.cpp
  ViewCommand.cpp
  ViewerScript.cpp
  ViewerSession.cpp
  WrapText.cpp
)
target_include_directories(asmplan_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(asmplan_app PUBLIC ASMPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(asmplan_app PUBLIC asmplan::core asmplan::render PRIVATE asmplan::cad)
if(TARGET CLI11::CLI11)
  target_link_libraries(asmplan_app PUBLIC CLI11::CLI11)
endif()

add_executable(asmplan main.cpp)
target_link_libraries(asmplan PRIVATE asmplan_app)
# The manual page and the bash completion, generated from the parser as the
# binary is built: build/share/man/man1/asmplan.1 and
# build/share/bash-completion/completions/asmplan.
set(ASMPLAN_SHARE ${CMAKE_BINARY_DIR}/share)
add_custom_command(TARGET asmplan POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASMPLAN_SHARE}/man/man1 ${ASMPLAN_SHARE}/bash-completion/completions
  COMMAND $<TARGET_FILE:asmplan> man > ${ASMPLAN_SHARE}/man/man1/asmplan.1
  COMMAND $<TARGET_FILE:asmplan> completion bash > ${ASMPLAN_SHARE}/bash-completion/completions/asmplan
  VERBATIM)
