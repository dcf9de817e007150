add_library(asmplan_core STATIC
  support/AtomicFile.cpp
  support/ClosestName.cpp
  support/FileKinds.cpp
  support/JsonReader.cpp
  support/MemoryBudget.cpp
  support/Remedy.cpp
  support/TemporaryOutput.cpp
  support/ThreadCrew.cpp
  support/WorkerThreads.cpp
  mesh/CollisionQueries.cpp
  mesh/ComponentGaps.cpp
  mesh/ContactDetection.cpp
  mesh/FclQueries.cpp
  mesh/FastenerDetection.cpp
  mesh/MeshErosion.cpp
  mesh/AssimpReader.cpp
  mesh/MeshLoader.cpp
  mesh/PlainObj.cpp
  mesh/PlyLayout.cpp
  mesh/MeshQuality.cpp
  mesh/MeshShape.cpp
  mesh/MeshWriter.cpp
  mesh/RayHits.cpp
  mesh/SilhouetteSweep.cpp
  mesh/FrameTree.cpp
  mesh/TrianglesMeet.cpp
  model/CostModel.cpp
  model/Hierarchy.cpp
  model/Joint.cpp
  model/PartSetSyntax.cpp
  model/Product.cpp
  model/Synthetic.cpp
  feasibility/BlockingCache.cpp
  feasibility/DirectionalBlocking.cpp
  feasibility/Directions.cpp
  feasibility/Interference.cpp
  feasibility/Interlock.cpp
  feasibility/Mobility.cpp
  feasibility/SplitFeasibility.cpp
  feasibility/Stability.cpp
  graph/AndOrGraph.cpp
  graph/AndOrGraphBuilder.cpp
  graph/ConfigurationNodes.cpp
  graph/JoinIndex.cpp
  graph/ProductAnalysis.cpp
  graph/SplitExplanation.cpp
  counting/Counts.cpp
  counting/FamilySizes.cpp
  counting/ModularCounts.cpp
  counting/StateGraph.cpp
  counting/StorageComparison.cpp
  search/AoStarSearch.cpp
  search/ClusterProposal.cpp
  search/ExhaustiveSearch.cpp
  search/GreedyDisassembly.cpp
  search/KBestTrees.cpp
  search/NoPlanReason.cpp
  search/Plan.cpp
  search/PlanCosts.cpp
  search/PlanSearch.cpp
  search/WeightTerms.cpp
  scheduling/ArmAssignment.cpp
  scheduling/ArrivalOrders.cpp
  scheduling/FixedSequence.cpp
  scheduling/MateCompletion.cpp
  scheduling/OnlinePolicy.cpp
  scheduling/PrecedenceDiagram.cpp
  scheduling/RepresentationComparison.cpp
  scheduling/ScheduleRun.cpp
  scheduling/Workstation.cpp
  animation/StepMotions.cpp
  animation/StoryCaption.cpp
  animation/Storyboard.cpp
  batch/BatchList.cpp
  batch/BatchResults.cpp
  batch/BatchSummary.cpp
  io/BlockingJson.cpp
  io/ExplanationJson.cpp
  io/GraphJson.cpp
  io/ImportedFolder.cpp
  io/ImportedPlanning.cpp
  io/PlanJson.cpp
  io/PoseJson.cpp
  io/ProductImport.cpp
  io/ProductLoader.cpp
  io/ScheduleJson.cpp
)
add_library(asmplan::core ALIAS asmplan_core)
# The reader through assimp and the collision queries through FCL are archive
# members of their own: the command line's modules define assimpReader() and
# collisionQueries() themselves (app/AssimpOnDemand.cpp, app/FclOnDemand.cpp),
# so the linker leaves these members, and libassimp and libfcl, out of them.
set_source_files_properties(mesh/AssimpReader.cpp mesh/FclQueries.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
find_package(Threads REQUIRED)  # the blocking relation is computed on every core
# Inside the build, "core/graph/AndOrGraph.hpp" from the repository root;
# installed, <asmplan/core/graph/AndOrGraph.hpp> (the headers' own includes
# are found through include/asmplan).
target_include_directories(asmplan_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/asmplan>)
set_target_properties(asmplan_core PROPERTIES EXPORT_NAME core)
set(asmplan_core_public_deps Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers)
set(asmplan_core_private_deps assimp::assimp PkgConfig::FCL Threads::Threads)
target_link_libraries(asmplan_core PUBLIC ${asmplan_core_public_deps} PRIVATE ${asmplan_core_private_deps})

# The fuzz build (scripts/fuzz: clang, instrumented for libFuzzer) compiles
# without optimisation the sources its targets link but never run: most of
# the core, which -O1 took twice as long to compile. The sources they run
# (libFuzzer's -print_coverage=1 over the corpora: the readers and parsers)
# keep the build's -O1, and come first on the link line, so that the inline
# functions both compile (std::string's, ...) are taken from them: the
# fuzzers run as fast. A fuzz target that reaches further runs the same,
# only slower there: add its sources here.
if(ASMPLAN_FUZZ)
  get_target_property(asmplan_core_sources asmplan_core SOURCES)
  set(asmplan_fuzz_linked ${asmplan_core_sources})
  list(FILTER asmplan_fuzz_linked EXCLUDE REGEX
       "^((support|model)/.*|mesh/(AssimpReader|MeshLoader|PlainObj|PlyLayout)|io/(PoseJson|ProductLoader)|graph/(AndOrGraph|JoinIndex)|scheduling/(FixedSequence|PrecedenceDiagram))\\.cpp$")
  list(REMOVE_ITEM asmplan_core_sources ${asmplan_fuzz_linked})
  set_property(TARGET asmplan_core PROPERTY SOURCES ${asmplan_core_sources})
  add_library(asmplan_core_linked STATIC ${asmplan_fuzz_linked})
  target_compile_options(asmplan_core_linked PRIVATE -O0)
  # Each calls the other: CMake repeats the pair on the link line.
  target_link_libraries(asmplan_core_linked PRIVATE asmplan_core ${asmplan_core_private_deps})
  target_link_libraries(asmplan_core PRIVATE asmplan_core_linked)
endif()

# STEP and IGES assemblies through Open CASCADE, in a library of its own so
# that only what reads CAD files links OCCT (about 40 shared libraries).
# OCCT's config also adds its own build's definitions (HAVE_TBB, ...) to
# this folder in RelWithDebInfo builds; they are not ours, so they are undone.
get_directory_property(asmplan_core_definitions COMPILE_DEFINITIONS)
find_package(OpenCASCADE REQUIRED CONFIG
             COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange)
set_directory_properties(PROPERTIES COMPILE_DEFINITIONS "${asmplan_core_definitions}")
# OCCT's imported targets carry no include directory, and are visible in this
# folder only: one interface target gives both to whoever needs OCCT (the CAD
# reader, the generator of the example STEP files). SYSTEM: warnings inside
# OCCT's headers do not break -Werror.
add_library(asmplan_occt INTERFACE)
add_library(asmplan::occt ALIAS asmplan_occt)
target_include_directories(asmplan_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(asmplan_occt INTERFACE
  TKXDESTEP TKXDEIGES TKXCAF TKSTEP TKSTEPBase TKIGES TKXSBase TKLCAF TKCAF TKMesh TKBO TKPrim TKShHealing TKTopAlgo
  TKBRep TKGeomBase TKG3d TKMath TKernel)

add_library(asmplan_cad STATIC io/CadAssembly.cpp)
add_library(asmplan::cad ALIAS asmplan_cad)
set_target_properties(asmplan_cad PROPERTIES EXPORT_NAME cad)
set_target_properties(asmplan_occt PROPERTIES EXPORT_NAME occt)
target_link_libraries(asmplan_cad PUBLIC asmplan_core PRIVATE asmplan_occt)
