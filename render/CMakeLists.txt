# The renderer: OSG on OSMesa (offscreen), Graphviz for layout. OSG, OSMesa
# and Graphviz stay private; the public headers speak core types and Images.
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(OSG REQUIRED IMPORTED_TARGET
  openscenegraph-osgViewer openscenegraph-osgText openscenegraph-osgGA openscenegraph-osgDB
  openscenegraph-osgUtil openscenegraph-osg)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
# The viewer's window: plain Xlib (no GLX), XTest for scripted input.
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11 xtst)

add_library(asmplan_render STATIC
  gl/GlContext.cpp
  gl/Image.cpp
  gl/OffscreenRenderer.cpp
  picture/Fonts.cpp
  picture/Picture.cpp
  picture/PictureOsg.cpp
  picture/PictureSvg.cpp
  picture/ProductScene.cpp
  picture/Thumbnails.cpp
  diagram/BarChart.cpp
  diagram/ChartTicks.cpp
  diagram/ScatterPlot.cpp
  diagram/Diagram.cpp
  diagram/DiagramLayout.cpp
  diagram/LayoutCrossings.cpp
  diagram/StateGraphDiagram.cpp
  viewer/ColumnCamera.cpp
  viewer/DiagramView.cpp
  viewer/PanelLayer.cpp
  viewer/ProductView.cpp
  viewer/ScreenWindow.cpp
  viewer/Viewer.cpp
  viewer/ViewerPanels.cpp
  video/Animation.cpp
  video/AnimationExport.cpp
  video/VideoWriter.cpp
)
add_library(asmplan::render ALIAS asmplan_render)
target_include_directories(asmplan_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(asmplan_render PROPERTIES EXPORT_NAME render)
# Xlib's headers define macros (None, Bool, Status, ...) that would leak into
# the files compiled with it in a unity batch.
set_source_files_properties(viewer/ScreenWindow.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# libOSMesa first: GL symbols must resolve to Mesa, not to glvnd's libGL stubs.
target_link_libraries(asmplan_render
  PUBLIC asmplan::core
  PRIVATE PkgConfig::OSMESA PkgConfig::OSG PkgConfig::GVC PkgConfig::IMGUI PkgConfig::LIBAV PkgConfig::X11 Threads::Threads stb dl)
