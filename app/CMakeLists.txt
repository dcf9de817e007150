add_library(asmplan_app STATIC
  AnimateCommand.cpp
  AnimationRequest.cpp
  BlockingCommand.cpp
  ClusterCommand.cpp
  CountCommand.cpp
  DiagramRequest.cpp
  ExplainCommand.cpp
  GraphCommand.cpp
  ImportCommand.cpp
  GraphSession.cpp
  PlanCommand.cpp
  PaperReport.cpp
  PlanSelection.cpp
  ProductArgument.cpp
  RenderCommand.cpp
  ReproduceCommand.cpp
  ScheduleChart.cpp
  ScheduleCommand.cpp
  StopSignal.cpp
  ViewCommand.cpp
  ViewerScript.cpp
  ViewerSession.cpp
  WrapText.cpp
)
target_include_directories(asmplan_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_app PUBLIC asmplan::core asmplan::render PRIVATE asmplan::cad)
if(TARGET CLI11::CLI11)
  target_link_libraries(asmplan_app PUBLIC CLI11::CLI11)
endif()

add_executable(asmplan main.cpp)
target_link_libraries(asmplan PRIVATE asmplan_app)
