# isoskin_ui: scene/ (VTK pipelines from core data, offscreen rendering; no Qt) and, with
# ISOSKIN_BUILD_GUI, widgets/ (Qt 5 widgets around a QVTKOpenGLNativeWidget viewport).

add_library(isoskin_ui STATIC
  scene/src/figure3.cpp
  scene/src/offscreen.cpp
  scene/src/render_backend.cpp
  scene/src/rig_scene.cpp
  scene/src/scene.cpp
  scene/src/scene_camera.cpp
  scene/src/scene_correction_layers.cpp
  scene/src/scene_field_layers.cpp
  scene/src/scene_focus.cpp
  scene/src/scene_impl.h
  scene/src/scene_input.cpp
  scene/src/scene_rig_layers.cpp
  scene/src/vtk_shapes.h
  scene/src/vtk_shapes.cpp
)
add_library(isoskin::ui ALIAS isoskin_ui)
target_include_directories(isoskin_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene/include)
target_link_libraries(isoskin_ui
  PUBLIC isoskin::core glm::glm
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore
          VTK::FiltersSources VTK::FiltersGeneral VTK::ImagingCore VTK::IOImage VTK::RenderingCore
          VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
          VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::InteractionStyle
          VTK::ChartsCore VTK::ViewsContext2D
          isoskin_warnings)
# VTK's object factories (OpenGL2, FreeType, ContextOpenGL2) register in every translation unit
# that includes their module headers; everything VTK lives in this library.
vtk_module_autoinit(TARGETS isoskin_ui MODULES ${VTK_LIBRARIES})

if(ISOSKIN_BUILD_GUI)
  add_subdirectory(widgets)
endif()
