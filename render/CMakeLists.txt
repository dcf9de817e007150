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
  Animation.cpp
  Viewer.cpp
  ScreenWindow.cpp
  AnimationExport.cpp
  BarChart.cpp
  Diagram.cpp
  DiagramLayout.cpp
  LayoutCrossings.cpp
  GlContext.cpp
  Image.cpp
  OffscreenRenderer.cpp
  Picture.cpp
  PictureOsg.cpp
  PictureSvg.cpp
  ProductScene.cpp
  StateGraphDiagram.cpp
  Thumbnails.cpp
  VideoWriter.cpp
)
add_library(asmplan::render ALIAS asmplan_render)
target_include_directories(asmplan_render PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa first: GL symbols must resolve to Mesa, not to glvnd's libGL stubs.
target_link_libraries(asmplan_render
  PUBLIC asmplan::core
  PRIVATE PkgConfig::OSMESA PkgConfig::OSG PkgConfig::GVC PkgConfig::IMGUI PkgConfig::LIBAV PkgConfig::X11 Threads::Threads stb dl)
