# isoskin_widgets: the rig inspector's Qt 5 widgets around a QVTKOpenGLNativeWidget viewport.
# VTK stays in the .cpp files; the public header is Qt and plain data only.

add_library(isoskin_widgets STATIC
  include/isoskin/ui/animation_export.h
  include/isoskin/ui/gui_app.h
  include/isoskin/ui/main_window.h
  include/isoskin/ui/rig_document.h
  src/bake_job.h
  src/bake_job.cpp
  src/bones_dock.h
  src/bones_dock.cpp
  src/diagnostics_dock.h
  src/diagnostics_dock.cpp
  src/document_pose.h
  src/document_pose.cpp
  src/export_dialog.h
  src/export_dialog.cpp
  src/export_job.h
  src/export_job.cpp
  src/freed_memory.h
  src/freed_memory.cpp
  src/gui_app.cpp
  src/import_job.h
  src/import_job.cpp
  src/import_limits_dialog.h
  src/import_limits_dialog.cpp
  src/import_limits_settings.h
  src/import_limits_settings.cpp
  src/job_progress.h
  src/job_status.h
  src/job_status.cpp
  src/layers_dock.h
  src/layers_dock.cpp
  src/main_window.cpp
  src/main_window_api.cpp
  src/method_bar.h
  src/method_bar.cpp
  src/params_dock.h
  src/params_dock.cpp
  src/params_panel.h
  src/params_panel.cpp
  src/rig_document_impl.h
  src/rig_document.cpp
  src/rig_document_bake.cpp
  src/rig_document_import.cpp
  src/timeline_dock.h
  src/timeline_dock.cpp
  src/tracking_job.h
  src/tracking_job.cpp
  src/vtk_views.h
  src/vtk_views.cpp
)
add_library(isoskin::widgets ALIAS isoskin_widgets)
set_target_properties(isoskin_widgets PROPERTIES AUTOMOC ON)
target_include_directories(isoskin_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(isoskin_widgets
  PUBLIC isoskin::ui isoskin::core Qt5::Widgets
  PRIVATE Qt5::Concurrent VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore
          VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ViewsContext2D
          VTK::ChartsCore VTK::InteractionStyle VTK::CommonCore
          isoskin_warnings)
vtk_module_autoinit(TARGETS isoskin_widgets MODULES ${VTK_LIBRARIES})
