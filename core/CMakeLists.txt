add_library(asmplan_core STATIC
  AndOrGraph.cpp
  AndOrGraphBuilder.cpp
  ArmAssignment.cpp
  ArrivalOrders.cpp
  ClosestName.cpp
  AoStarSearch.cpp
  AtomicFile.cpp
  ClusterProposal.cpp
  ComponentGaps.cpp
  ContactDetection.cpp
  FastenerDetection.cpp
  FileKinds.cpp
  CostModel.cpp
  Counts.cpp
  DirectionalBlocking.cpp
  SilhouetteSweep.cpp
  Interlock.cpp
  ExhaustiveSearch.cpp
  FamilySizes.cpp
  FixedSequence.cpp
  GraphJson.cpp
  GreedyDisassembly.cpp
  Hierarchy.cpp
  Interference.cpp
  JoinIndex.cpp
  Directions.cpp
  Joint.cpp
  JsonReader.cpp
  KBestTrees.cpp
  MateCompletion.cpp
  MeshErosion.cpp
  MeshLoader.cpp
  MeshQuality.cpp
  MeshShape.cpp
  MeshWriter.cpp
  Mobility.cpp
  ModularCounts.cpp
  NoPlanReason.cpp
  OnlinePolicy.cpp
  RepresentationComparison.cpp
  PartSetSyntax.cpp
  Plan.cpp
  PlanCosts.cpp
  PlanSearch.cpp
  PrecedenceDiagram.cpp
  PoseJson.cpp
  Product.cpp
  ProductAnalysis.cpp
  ProductImport.cpp
  RayHits.cpp
  ProductLoader.cpp
  SplitExplanation.cpp
  SplitFeasibility.cpp
  Stability.cpp
  StateGraph.cpp
  StorageComparison.cpp
  StepMotions.cpp
  Storyboard.cpp
  Synthetic.cpp
  TemporaryOutput.cpp
  WeightTerms.cpp
  WorkerThreads.cpp
  Workstation.cpp
)
add_library(asmplan::core ALIAS asmplan_core)
find_package(Threads REQUIRED)  # the blocking relation is computed on every core
target_include_directories(asmplan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers
  PRIVATE assimp::assimp PkgConfig::FCL Threads::Threads)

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

add_library(asmplan_cad STATIC CadAssembly.cpp)
add_library(asmplan::cad ALIAS asmplan_cad)
target_link_libraries(asmplan_cad PUBLIC asmplan_core PRIVATE asmplan_occt)
