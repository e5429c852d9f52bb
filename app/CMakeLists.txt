add_executable(isoskin-cli
  cli/main.cpp
  cli/command_info.cpp
  cli/command_deform.cpp
  cli/progress_line.cpp
)
target_link_libraries(isoskin-cli PRIVATE isoskin::core CLI11::CLI11 isoskin_warnings)
install(TARGETS isoskin-cli RUNTIME DESTINATION bin)
