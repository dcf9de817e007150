# The tests that take longest under the sanitizers (seconds, CI's suite),
# for ctest -j to start first. A fresh build has no timings of its own yet:
# ctest would start tests in order, and the last long ones would run alone
# on one core (half a minute of the CI run). Later runs in the same build
# use the timings ctest keeps (Testing/Temporary/CTestCostData.txt).
# Included by CTest after the discovered tests (tests/CMakeLists.txt, which
# gives the tests it adds itself their COST there).
foreach(entry
    ErrorCatalogue.EveryExampleGivesItsMessage:88
    Docs.ReadmeCommandsRun:75
    PaperReport.EveryCommandOfTheReportGivesItsItem:34
    Viewer.WindowUnderXvfbShowsTheHeadlessFrames:23
    PaperReport.CommittedCopyIsCurrent:17
    Schedule.ExactSearchMatchesBreadthFirstOnSmallProducts:17
    ReproducibleOutput.DiagramsAreTheSameAcrossRuns:11
    CliConventions.OneBestPlanInEveryCommand:10
    ReproducibleOutput.PngDiagramsAndAnimationFramesAreTheSameForAnyThreadCount:10)
  string(REPLACE ":" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 seconds)
  set_tests_properties("${name}" PROPERTIES COST ${seconds})
endforeach()
