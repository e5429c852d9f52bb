# GUI tests (QtTest, label `gui`): the main window on the default rig, layers, timeline, posing,
# picking, re-bake and cancel, bad files, drag and drop; File > Export animation (export_test).
# They need an X display; without one they run under `xvfb-run -a` (the wrapper below), so they
# also run from a plain ctest.

add_executable(isoskin_gui_test main_window_test.cpp)
set_target_properties(isoskin_gui_test PROPERTIES AUTOMOC ON)
target_include_directories(isoskin_gui_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(isoskin_gui_test PRIVATE isoskin::widgets Qt5::Test isoskin_warnings)

add_test(NAME gui.main_window
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:isoskin_gui_test>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.cmake)
set_tests_properties(gui.main_window PROPERTIES LABELS gui TIMEOUT 300)

# File > Export animation: the dialog, the background export, Cancel and the error paths.
add_executable(isoskin_gui_export_test export_test.cpp)
set_target_properties(isoskin_gui_export_test PROPERTIES AUTOMOC ON)
target_include_directories(isoskin_gui_export_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(isoskin_gui_export_test PRIVATE isoskin::widgets Qt5::Test isoskin_warnings)

add_test(NAME gui.export
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:isoskin_gui_export_test>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/export_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.cmake)
set_tests_properties(gui.export PROPERTIES LABELS gui TIMEOUT 600)
