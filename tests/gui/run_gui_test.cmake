# Runs the QtTest binary EXE with its settings in WORK (not the user's), on an Xvfb of its own
# when there is no display (with_display.sh).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{XDG_CONFIG_HOME} ${WORK}/config)
set(ENV{ISOSKIN_TEST_WORK} ${WORK})
set(cmd sh ${CMAKE_CURRENT_LIST_DIR}/../render/with_display.sh ${EXE})
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "GUI tests failed (exit ${rc})")
endif()
