# Render regression tests (label `render`): each case renders the inspector's scene (or the
# Figure-3 chart) offscreen to PNG and compares it with tests/render/baselines/NAME.png.
# Images are 400x300 (the chart 640x300) to stay cheap under Mesa's llvmpipe. Regenerate every
# baseline (then open each one and check it shows what its name says) with:
#   ISOSKIN_UPDATE_BASELINES=1 ctest --test-dir build/dev -L render
# Without a display each case runs under `xvfb-run -a`.

set(render_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${render_out})
set(render_baselines ${CMAKE_CURRENT_SOURCE_DIR}/baselines)

# The correction and stop-reason layers, fed with a stand-in (DQS - LBS displacement): a test of
# the scene itself, never shown to users as implicit output.
add_executable(isoskin_render_scene_case render_scene_case.cpp)
target_link_libraries(isoskin_render_scene_case PRIVATE isoskin::core isoskin::ui isoskin_warnings)

# isoskin_render_test(NAME TOOL ARGS... [THRESHOLD t] [MODEL path])
#   TOOL: render or plot (isoskin-cli subcommands) or scene (isoskin_render_scene_case).
#   MODEL: a file under ISOSKIN_MODELS_DIR; the case is skipped when it is absent.
function(isoskin_render_test name tool)
  cmake_parse_arguments(R "" "THRESHOLD;MODEL" "ARGS" ${ARGN})
  if(NOT DEFINED R_THRESHOLD)
    set(R_THRESHOLD 0.002)
  endif()
  if(tool STREQUAL "scene")
    set(exe $<TARGET_FILE:isoskin_render_scene_case>)
  else()
    set(exe $<TARGET_FILE:isoskin-cli>|${tool})
  endif()
  if(DEFINED R_MODEL AND NOT EXISTS "${ISOSKIN_MODELS_DIR}/${R_MODEL}")
    add_test(NAME render.${name} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: model absent: ${ISOSKIN_MODELS_DIR}/${R_MODEL}")
    set_tests_properties(render.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS render)
    return()
  endif()
  string(JOIN "|" cmd ${exe} ${R_ARGS})
  add_test(NAME render.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${cmd} -DOUT=${render_out}/${name}.png
                   -DREF=${render_baselines}/${name}.png -DTHRESHOLD=${R_THRESHOLD}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(render.${name} PROPERTIES LABELS render TIMEOUT 120)
endfunction()

set(small --size 400x300)
set(bend --clip bend --frame last)

isoskin_render_test(arm_rest_lbs render ARGS default --method lbs --layers mesh,skeleton ${small})
isoskin_render_test(arm_bend120_lbs render ARGS default ${bend} --method lbs --layers mesh,skeleton ${small})
isoskin_render_test(arm_bend120_dqs render ARGS default ${bend} --method dqs --layers mesh,skeleton ${small})
isoskin_render_test(arm_bend120_lbs_dqs render ARGS default ${bend} --method lbs,dqs ${small})
isoskin_render_test(arm_twist180_lbs render ARGS default --clip twist --frame last --method lbs ${small})
isoskin_render_test(arm_isosurfaces render ARGS default ${bend} --layers mesh,isosurfaces,skeleton
                    --resolution 32 ${small})
isoskin_render_test(arm_isosurface_upper render ARGS default --layers isosurfaces,samples,skeleton
                    --bone shoulder --resolution 32 ${small})
isoskin_render_test(arm_culling render ARGS default --layers mesh,culling,skeleton ${small})
isoskin_render_test(arm_samples render ARGS default --layers mesh,samples ${small})
isoskin_render_test(arm_correction_map scene ARGS correction ${small})
isoskin_render_test(arm_stop_reasons scene ARGS stops ${small})
isoskin_render_test(arm_figure3_lbs_dqs plot ARGS default ${bend} --values lbs-dqs --size 640x300)
isoskin_render_test(cesium_man_walk_lbs render MODEL cesium_man/cesium_man.gltf
                    ARGS ${ISOSKIN_MODELS_DIR}/cesium_man/cesium_man.gltf --clip 0 --frame 15
                    --method lbs --layers mesh,skeleton ${small})
# A close view: the skin around the elbow (the upper arm's and the forearm's within a bone's
# length of it), seen from 60 degrees to the right and 20 above.
isoskin_render_test(arm_bend120_elbow_focus render ARGS default ${bend} --method dqs
                    --focus elbow --view 60,20 --layers mesh,skeleton ${small})

# Under the implicit deformer (the fields are baked at resolution 32 to stay cheap; the default
# correction.mode, tracking, but for the one stateless image). A change of the deformer's results
# changes these images: regenerate them as above and look at them.
set(implicit --method implicit --resolution 32)
isoskin_render_test(arm_rest_implicit render THRESHOLD 0.005
                    ARGS default ${implicit} --layers mesh,skeleton ${small})
isoskin_render_test(arm_bend120_implicit render THRESHOLD 0.005
                    ARGS default ${bend} ${implicit} --layers mesh,skeleton ${small})
# Stateless: the inner elbow bulges, where tracking's two skins slide up to the contact and
# meet in a crease.
isoskin_render_test(arm_bend120_implicit_stateless render THRESHOLD 0.005
                    ARGS default ${bend} ${implicit} --layers mesh,skeleton ${small}
                    --params ${PROJECT_SOURCE_DIR}/tests/quality/stateless.json)
isoskin_render_test(arm_bend120_lbs_implicit render THRESHOLD 0.005
                    ARGS default ${bend} --method lbs,implicit --resolution 32 ${small})
isoskin_render_test(arm_bend120_implicit_correction render THRESHOLD 0.005
                    ARGS default ${bend} ${implicit} --layers mesh,correction ${small})
# Side by side, the correction colours the implicit mesh, wherever it stands.
isoskin_render_test(arm_bend120_lbs_implicit_correction render THRESHOLD 0.005
                    ARGS default ${bend} --method lbs,implicit --resolution 32
                    --layers mesh,correction ${small})
isoskin_render_test(arm_figure3_implicit plot THRESHOLD 0.005
                    ARGS default ${bend} --values implicit --resolution 32 --size 640x300)
isoskin_render_test(arm_bend120_implicit_stops render THRESHOLD 0.005
                    ARGS default ${bend} ${implicit} --layers mesh,stops ${small})
# The fold tracked to 150 degrees (2.5 degrees a frame), from below the elbow, DQS beside it:
# DQS's forearm sinks into the upper arm (280 crossing pairs); tracking's two skins meet along a
# contact and bulge beside it (0 pairs, a wavy contact line). The fields at their default
# resolution, as measured in core/implicit/README.md.
isoskin_render_test(arm_fold150_dqs_tracking render THRESHOLD 0.005
                    ARGS default --clip fold --fps 33 --frame 60 --method dqs,implicit
                    --params ${PROJECT_SOURCE_DIR}/tests/quality/tracking.json --focus elbow
                    --view 0,-30 ${small})
# The same at 165 degrees, where tracking falls short (core/implicit/LIMITS.md): DQS's forearm
# lies inside the upper arm; tracking keeps the two apart along most of the arm, the contact
# line is smooth but for a few small teeth and the skin beside it is wavy (105 crossing pairs,
# the issue asks for at most 10; before the spike smoothing the contact had teeth along both its
# edges). A baseline of the shortfall: an improvement changes it and is looked at.
isoskin_render_test(arm_fold165_dqs_tracking render THRESHOLD 0.005
                    ARGS default --clip fold --fps 33 --frame 66 --method dqs,implicit
                    --params ${PROJECT_SOURCE_DIR}/tests/quality/tracking.json --focus elbow
                    --view 0,-30 ${small})
# The male's left knee at frame 8 of Man_RunningJump (bent 120 degrees), from behind and to its
# left: DQS's calf sinks into the thigh (113 crossing pairs in the frame); tracking lays it along
# the thigh with a crease between them (24 pairs, none between the shin and its own thigh: the
# left shin crosses the right thigh there).
set(male quaternius_smooth_male/Smooth_Male_Casual.fbx)
isoskin_render_test(male_runningjump_knee_dqs_tracking render THRESHOLD 0.005 MODEL ${male}
                    ARGS ${ISOSKIN_MODELS_DIR}/${male} --clip Man_RunningJump --frame 8
                    --method dqs,implicit --params ${PROJECT_SOURCE_DIR}/tests/quality/tracking.json
                    --focus LowerLeg.L --view -120 ${small})

# The harness itself: messages and exit codes without a display, unknown backends and layers,
# and a render that differs from its reference (exit 1, a difference image beside the output).
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
set(cli $<TARGET_FILE:isoskin-cli>)
function(isoskin_render_harness name code)
  cmake_parse_arguments(H "" "STDERR;STDOUT" "ARGS" ${ARGN})
  string(JOIN "|" cmd ${H_ARGS})
  set(defs -DCMD=${cmd} -DCODE=${code})
  foreach(key STDOUT STDERR)
    if(DEFINED H_${key})
      list(APPEND defs "-D${key}=${H_${key}}")
    endif()
  endforeach()
  add_test(NAME render.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${expect})
  set_tests_properties(render.${name} PROPERTIES LABELS render)
endfunction()
isoskin_render_harness(no_display 1 ARGS env -u DISPLAY ${cli} render default -o ${render_out}/no_display.png
                       STDERR "no display.*xvfb-run")
isoskin_render_harness(plot_no_display 1 ARGS env -u DISPLAY ${cli} plot default -o ${render_out}/plot_no_display.png
                       STDERR "no display")
isoskin_render_harness(backend_egl 1 ARGS ${cli} render default --rendering-backend egl
                       -o ${render_out}/backend_egl.png STDERR "'egl' is not in this VTK build")
isoskin_render_harness(backend_osmesa 1 ARGS ${cli} render default --rendering-backend osmesa
                       -o ${render_out}/backend_osmesa.png STDERR "'osmesa' is not in this VTK build")
isoskin_render_harness(backend_unknown 2 ARGS ${cli} render default --rendering-backend vulkan
                       -o ${render_out}/backend_unknown.png STDERR "rendering-backend")
# Under xvfb-run when there is no display.
set(shown sh ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh ${cli})
isoskin_render_harness(unknown_layer 1 ARGS ${shown} render default
                       --layers mesh,bogus -o ${render_out}/unknown_layer.png STDERR "unknown layer 'bogus'")
isoskin_render_harness(correction_needs_implicit 1 ARGS ${shown} render
                       default --layers correction -o ${render_out}/correction_needs_implicit.png
                       STDERR "method implicit")
isoskin_render_harness(focus_unknown_joint 1 ARGS ${shown} render default --focus knee
                       -o ${render_out}/focus_unknown_joint.png STDERR "--focus: the model has no joint 'knee'")
isoskin_render_harness(view_malformed 1 ARGS ${shown} render default --view 30,north
                       -o ${render_out}/view_malformed.png STDERR "--view: '30,north': expected")
isoskin_render_harness(view_too_steep 1 ARGS ${shown} render default --view 0,100
                       -o ${render_out}/view_too_steep.png STDERR "elevation within")
isoskin_render_harness(reference_differs 1 ARGS ${shown} render default
                       ${bend} ${small} -o ${render_out}/differs.png
                       --reference ${render_baselines}/arm_rest_lbs.png
                       STDOUT "DIFFERENT.*differs.diff.png" STDERR "differs from the reference")
isoskin_render_harness(reference_missing 1 ARGS ${shown} render default
                       ${small} -o ${render_out}/reference_missing.png --reference ${render_out}/none.png
                       STDERR "no such reference image")
# Fields baked for another model are refused (cli.bake_fox writes fox.vdb).
if(IS_DIRECTORY "${ISOSKIN_MODELS_DIR}")
  isoskin_render_harness(fields_of_another_model 1 ARGS ${shown} render default --method implicit
                         --fields ${CMAKE_BINARY_DIR}/tests/cli/scratch/fox.vdb
                         -o ${render_out}/fields_of_another_model.png
                         STDERR "fox.vdb: was baked for another model")
  set_tests_properties(render.fields_of_another_model PROPERTIES FIXTURES_REQUIRED fox_fields)
endif()
if(TARGET isoskin)
  isoskin_render_harness(gui_no_display 1 ARGS env -u DISPLAY -u WAYLAND_DISPLAY
                         -u QT_QPA_PLATFORM $<TARGET_FILE:isoskin> STDERR "no display")
  # The inspector's options are checked as isoskin-cli's are: refused with the option named.
  set(gui sh ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh $<TARGET_FILE:isoskin>)
  set(gui_shot --screenshot ${render_out}/gui_refused.png)
  isoskin_render_harness(gui_unknown_clip 1 ARGS ${gui} default --clip run ${gui_shot}
                         STDERR "--clip: the model has no clip 'run' \\(clips: 'bend'")
  isoskin_render_harness(gui_bad_frame 1 ARGS ${gui} default --clip bend --frame 1.5 ${gui_shot}
                         STDERR "--frame: expected a frame number >= 0 or 'last', got '1.5'")
  isoskin_render_harness(gui_unknown_bone 1 ARGS ${gui} default --bone knee ${gui_shot}
                         STDERR "--bone: the model has no bone 'knee'")
  isoskin_render_harness(gui_unknown_method 1 ARGS ${gui} default --method mush ${gui_shot}
                         STDERR "--method: 'mush' is not one of implicit")
  isoskin_render_harness(gui_unknown_layer 1 ARGS ${gui} default --layers mesh,bogus ${gui_shot}
                         STDERR "--layers: unknown layer 'bogus'")
  isoskin_render_harness(gui_bad_size 1 ARGS ${gui} default --size 800by600 ${gui_shot}
                         STDERR "--size: '800by600': expected WIDTHxHEIGHT")
  if(IS_DIRECTORY "${ISOSKIN_MODELS_DIR}")
    # A model opened in the background: the clip is checked once it is in.
    isoskin_render_harness(gui_unknown_clip_of_a_model 1 ARGS ${gui}
                           ${ISOSKIN_MODELS_DIR}/fox/Fox.glb --clip Gallop ${gui_shot}
                           STDERR "--clip: the model has no clip 'Gallop' \\(clips: 'Survey', 'Walk', 'Run'\\)")
    isoskin_render_harness(gui_clip_by_action_name 0 ARGS ${gui}
                           ${ISOSKIN_MODELS_DIR}/quaternius_smooth_male/Smooth_Male_Casual.fbx
                           --clip Man_RunningJump --frame last --method lbs
                           --screenshot ${render_out}/gui_clip_by_action_name.png STDOUT "wrote")
  endif()
endif()
