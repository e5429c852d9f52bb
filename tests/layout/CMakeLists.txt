# The module layout of core/ (core/README.md): includes point down the data flow, no cycles, no
# Qt or VTK in core, no source over 500 lines. The self test shows the check can fail.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout.modules
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.check_fails_on_breaches
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/self_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.modules layout.check_fails_on_breaches PROPERTIES LABELS layout)
