# The real-characters quality table as tests (label `quality`): one test per clip, asserting
# the implicit method's targets against LBS, DQS and Delta Mush (quality_table.py says which).
# Registered by default (-DISOSKIN_QUALITY_TESTS=OFF leaves them out); `ctest --preset dev -L
# quality` runs them alone. To print the whole table:
# `python3 tests/quality/quality_table.py build/release/app/isoskin-cli MODELS_DIR --jobs 2`.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(cases male_RunningJump male_Sitting male_Punch male_Death horse_lay_to_idle horse_Sleep
          cesium_man_walk fox_Run mannequiny_run mannequiny_air_land robot_Punch robot_Sitting)
# The default parameters (correction.mode tracking): the targets, and no more pairs than the
# stateless correction (--stateless-too).
foreach(case ${cases})
  add_test(NAME quality.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality_table.py
                   $<TARGET_FILE:isoskin-cli> ${ISOSKIN_MODELS_DIR} --case ${case} --stateless-too)
  set_tests_properties(quality.${case} PROPERTIES LABELS quality SKIP_REGULAR_EXPRESSION "SKIPPED"
                                                 TIMEOUT 600)
endforeach()
# The same targets in correction.mode stateless (core/implicit/README.md has both tables).
foreach(case ${cases})
  add_test(NAME quality.stateless.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality_table.py
                   $<TARGET_FILE:isoskin-cli> ${ISOSKIN_MODELS_DIR} --case ${case} --params
                   ${CMAKE_CURRENT_SOURCE_DIR}/stateless.json)
  set_tests_properties(quality.stateless.${case}
                       PROPERTIES LABELS quality SKIP_REGULAR_EXPRESSION "SKIPPED" TIMEOUT 600)
endforeach()
