# GUI tests (QtTest, label `gui`): the main window on the default rig, layers, timeline, posing,
# picking, re-bake and cancel, bad files, drag and drop; File > Export animation (export_test);
# opening a model in the background with Cancel (import_test); File > Import limits
# (import_limits_test); tracking mode in the background (tracking_test); many models and
# cancelled re-bakes in a row without the memory growing (churn_test).
# They need an X display; without one they run under `xvfb-run -a` (the wrapper below), so they
# also run from a plain ctest.

# One QtTest binary NAME from SOURCE, run as the CTest `gui.TEST` in its own work folder.
function(isoskin_gui_test name source test)
  add_executable(${name} ${source} gui_test_support.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_compile_definitions(${name} PRIVATE ISOSKIN_MODELS_DIR="${ISOSKIN_MODELS_DIR}")
  target_link_libraries(${name} PRIVATE isoskin::widgets Qt5::Test isoskin_warnings)
  add_test(NAME gui.${test}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${name}>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${test}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.cmake)
  set_tests_properties(gui.${test} PROPERTIES LABELS gui TIMEOUT 300)
endfunction()

isoskin_gui_test(isoskin_gui_test main_window_test.cpp main_window)
# File > Export animation: the dialog, the background export, Cancel and the error paths.
isoskin_gui_test(isoskin_gui_export_test export_test.cpp export)
# Opening a model: the worker thread and process, the busy bar, Cancel, crashes and limits.
isoskin_gui_test(isoskin_gui_import_test import_test.cpp import)
# File > Import limits: the dialog, the limits kept in QSettings, a tiny one on a real model.
isoskin_gui_test(isoskin_gui_import_limits_test import_limits_test.cpp import_limits)
# correction.mode = tracking in the viewport: the worker thread, the core's bytes, a jump back,
# Cancel, playback.
isoskin_gui_test(isoskin_gui_tracking_test tracking_test.cpp tracking)
# 30 shared models opened (some dropped) and 20 re-bakes started and cancelled: with the same
# model open a round apart, the heap in use grows by at most 10 MB and the resident memory by at
# most 50 MB.
isoskin_gui_test(isoskin_gui_churn_test churn_test.cpp churn)
# Mesa's llvmpipe rasterises in threads of its own, whose buffers (about 38 MB) come and go with
# the timing of the renders: with them the heap in use at one point of the churn read 112 or 150
# MB from run to run under load. Rasterising in the calling thread, it reads the same to 0.1 MB.
set_tests_properties(gui.churn PROPERTIES ENVIRONMENT LP_NUM_THREADS=0)
