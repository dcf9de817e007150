# The Python module `asmplan` (docs/python.md): the package asmplan/ with
# its extension _asmplan, built into build/python/asmplan (PYTHONPATH=
# build/python imports it from the build tree) and installed into
# lib/python3/dist-packages, where Debian's python3 finds it under
# /usr/local. (Python and pybind11 are found in CMakeLists.txt.)

set(ASMPLAN_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/asmplan)
pybind11_add_module(asmplan_python MODULE NO_EXTRAS
  Module.cpp
  ErrorBindings.cpp
  ProductBindings.cpp
  ImportBindings.cpp
  BlockingBindings.cpp
  GraphBindings.cpp
  PlanBindings.cpp
  PlanResultObject.cpp
  StateGraphBindings.cpp
  ScheduleBindings.cpp
)
set_target_properties(asmplan_python PROPERTIES OUTPUT_NAME _asmplan LIBRARY_OUTPUT_DIRECTORY ${ASMPLAN_PYTHON_DIR})
target_link_libraries(asmplan_python PRIVATE asmplan::core)
target_compile_definitions(asmplan_python PRIVATE ASMPLAN_VERSION="${PROJECT_VERSION}")
target_compile_options(asmplan_python PRIVATE ${ASMPLAN_GLUE_OPT})
# The core's symbols stay inside the extension.
target_link_options(asmplan_python PRIVATE -Wl,--exclude-libs,ALL)

# The pictures: a second extension, _render, with the renderer, which the
# package loads at the first picture (app/python/render/RenderModule.cpp).
pybind11_add_module(asmplan_python_render MODULE NO_EXTRAS
  render/RenderModule.cpp
  ${PROJECT_SOURCE_DIR}/app/AnimationRequest.cpp
  ${PROJECT_SOURCE_DIR}/app/DiagramRequest.cpp
  ${PROJECT_SOURCE_DIR}/app/PlanSelection.cpp
)
set_target_properties(asmplan_python_render PROPERTIES OUTPUT_NAME _render LIBRARY_OUTPUT_DIRECTORY ${ASMPLAN_PYTHON_DIR})
target_include_directories(asmplan_python_render PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_python_render PRIVATE asmplan::render asmplan::core)
target_compile_options(asmplan_python_render PRIVATE ${ASMPLAN_GLUE_OPT})
target_link_options(asmplan_python_render PRIVATE -Wl,--exclude-libs,ALL)

# The STEP and IGES reader: a third extension, _cad, with Open CASCADE,
# loaded for the first CAD file imported (app/python/cad/CadModule.cpp).
pybind11_add_module(asmplan_python_cad MODULE NO_EXTRAS cad/CadModule.cpp)
set_target_properties(asmplan_python_cad PROPERTIES OUTPUT_NAME _cad LIBRARY_OUTPUT_DIRECTORY ${ASMPLAN_PYTHON_DIR})
target_include_directories(asmplan_python_cad PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_python_cad PRIVATE asmplan::cad asmplan::core)
target_compile_options(asmplan_python_cad PRIVATE ${ASMPLAN_GLUE_OPT})
target_link_options(asmplan_python_cad PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python files, beside the extension.
set(asmplan_python_files asmplan/__init__.py)
foreach(file ${asmplan_python_files})
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

set(ASMPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages/asmplan)
install(TARGETS asmplan_python asmplan_python_render asmplan_python_cad LIBRARY DESTINATION ${ASMPLAN_PYTHON_INSTALL_DIR})
install(FILES ${asmplan_python_files} DESTINATION ${ASMPLAN_PYTHON_INSTALL_DIR})
