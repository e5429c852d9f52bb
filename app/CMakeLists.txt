add_executable(isoskin-cli
  cli/main.cpp
  cli/cli_inputs.cpp
  cli/command_bake.cpp
  cli/command_compare.cpp
  cli/command_info.cpp
  cli/command_isosurface.cpp
  cli/command_deform.cpp
  cli/command_diagnose.cpp
  cli/progress_line.cpp
  cli/command_render.cpp
  cli/render_common.cpp
  cli/render_plot.cpp
)
target_link_libraries(isoskin-cli PRIVATE isoskin::core isoskin::ui CLI11::CLI11 isoskin_warnings)
install(TARGETS isoskin-cli RUNTIME DESTINATION bin)

# The import sandbox's worker (isoskin/rig/import_sandbox.h), beside the programs that start it.
add_executable(isoskin-import import_worker/main.cpp)
target_link_libraries(isoskin-import PRIVATE isoskin::core isoskin_warnings)
include(GNUInstallDirs)
install(TARGETS isoskin-import RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/isoskin)
add_dependencies(isoskin-cli isoskin-import)

if(ISOSKIN_BUILD_GUI)
  add_subdirectory(gui)
  add_dependencies(isoskin isoskin-import)
endif()
