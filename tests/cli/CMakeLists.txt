# CLI behaviour: exit codes (0 ok, 1 input error, 2 usage error), messages, outputs.

set(cli $<TARGET_FILE:isoskin-cli>)
set(tmp ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${tmp})
set(models ${ISOSKIN_MODELS_DIR})

# isoskin_cli_test(NAME CODE ARGS... [STDOUT re] [STDERR re] [PREPARE p] [FILE_SIZE f] [NO_FILE f]
#                  [MODELS] [SETUP fixture] [REQUIRES fixture])
# MODELS: skipped when the shared models folder is absent. SETUP/REQUIRES: a test that makes a
# file other tests read (CTest fixtures, so they run in order and together).
function(isoskin_cli_test name code)
  cmake_parse_arguments(T "MODELS" "STDOUT;STDERR;PREPARE;FILE_SIZE;NO_FILE;SETUP;REQUIRES" "ARGS"
                        ${ARGN})
  string(JOIN "|" joined ${cli} ${T_ARGS})
  set(defs -DCMD=${joined} -DCODE=${code})
  foreach(key STDOUT STDERR PREPARE FILE_SIZE NO_FILE)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  if(T_MODELS AND NOT IS_DIRECTORY "${models}")
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: shared models folder absent: ${models}")
    set_tests_properties(cli.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS cli)
    return()
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  if(DEFINED T_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_SETUP})
  endif()
  if(DEFINED T_REQUIRES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_REQUIRES})
  endif()
endfunction()

# Help and usage.
isoskin_cli_test(help 0 ARGS --help STDOUT "info.*deform")
isoskin_cli_test(info_help 0 ARGS info --help STDOUT "--anim.*--json")
isoskin_cli_test(deform_help 0 ARGS deform --help STDOUT "--frames.*--method")
isoskin_cli_test(no_command 2 ARGS STDERR "subcommand")
isoskin_cli_test(unknown_option 2 ARGS info default --bogus STDERR "bogus")
isoskin_cli_test(deform_needs_output 2 ARGS deform default --method lbs STDERR "output")
isoskin_cli_test(deform_bad_method 2 ARGS deform default --method xyz -o ${tmp}/x.pc2 STDERR "method")
isoskin_cli_test(deform_bad_frames 2 ARGS deform default --method lbs --frames 9:2 -o ${tmp}/x.pc2
                 STDERR "before the first")
isoskin_cli_test(deform_bad_fps 2 ARGS deform default --method lbs --fps 0 -o ${tmp}/x.pc2 STDERR "fps")

# The default rig.
isoskin_cli_test(info_default 0 ARGS info default STDOUT "vertices +2594.*triangles +5184.*shoulder.*elbow.*wrist.*bend.*twist")
isoskin_cli_test(info_default_json 0 ARGS info default --json STDOUT "\"vertices\": 2594")
# 61 frames (0..60 at 30 fps over 2 s) of 2594 vertices: 32 + 61 * 2594 * 12 bytes.
isoskin_cli_test(deform_default_pc2 0 ARGS deform default --clip bend --method dqs -o ${tmp}/bend.pc2
                 STDOUT "wrote 61 frames" STDERR "deform dqs: 100%" FILE_SIZE ${tmp}/bend.pc2:1898840)
isoskin_cli_test(deform_default_obj 0 ARGS deform default --clip twist --frames 0:60:30 --method lbs
                 -o ${tmp}/twist_{frame}.obj STDOUT "wrote 3 frames.*twist_0000.obj .. .*twist_0060.obj")
isoskin_cli_test(deform_rotate 0 ARGS deform default --rotate elbow=90,0,0 --method lbs -o ${tmp}/rot.pc2
                 STDOUT "wrote 1 frames" FILE_SIZE ${tmp}/rot.pc2:31160)
isoskin_cli_test(deform_bad_rotate 1 ARGS deform default --rotate knee=90,0,0 --method lbs -o ${tmp}/r.pc2
                 STDERR "no joint named 'knee'" NO_FILE ${tmp}/r.pc2)
isoskin_cli_test(deform_unknown_clip 1 ARGS deform default --clip run --method lbs -o ${tmp}/c.pc2
                 STDERR "no clip 'run' \\(clips: 'bend', 'twist', 'fold'\\)" NO_FILE ${tmp}/c.pc2)
# Blender's "Armature|Action" clips answer to the action's name alone.
isoskin_cli_test(compare_clip_by_action_name 0 MODELS ARGS compare
                 ${models}/quaternius_smooth_male/Smooth_Male_Casual.fbx --clip Man_RunningJump
                 --frames 0:0 --methods lbs STDOUT "clip HumanArmature.Man_RunningJump, 1 frames")
isoskin_cli_test(deform_unknown_output 2 ARGS deform default --method lbs -o ${tmp}/out.fbx
                 STDERR "out.fbx' is not an output format: use .glb.*.gltf.*.pc2.*.mdd.*\\{frame\\}"
                 NO_FILE ${tmp}/out.fbx)
# MDD: 8-byte big-endian header, 61 times, 61 frames of 2594 vertices: 8 + 61 * 4 + 61 * 2594 * 12.
isoskin_cli_test(deform_default_mdd 0 ARGS deform default --clip bend --method dqs -o ${tmp}/bend.mdd
                 STDOUT "wrote 61 frames.*bend.mdd: 1899060 bytes" FILE_SIZE ${tmp}/bend.mdd:1899060)
isoskin_cli_test(deform_bad_cache_axes 2 ARGS deform default --method lbs --cache-axes z -o ${tmp}/x.mdd
                 STDERR "cache-axes")
isoskin_cli_test(deform_missing_folder 1 ARGS deform default --method lbs -o ${tmp}/no/such/dir/x.pc2
                 STDERR "cannot create the output file")
# Implicit skinning: fields baked first, then the correction; parameters from JSON, refused with
# the key named. 3 frames of 2594 vertices: 32 + 3 * 2594 * 12 bytes.
isoskin_cli_test(deform_implicit 0 ARGS deform default --clip bend --frames 0:60:30 --method implicit
                 -o ${tmp}/bend_implicit.pc2 STDOUT "wrote 3 frames" STDERR "fit and bake: 100%.*deform implicit: 100%"
                 FILE_SIZE ${tmp}/bend_implicit.pc2:93416)
isoskin_cli_test(deform_implicit_params 0 ARGS deform default --clip twist --frames 60:60 --method implicit
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_implicit.json -o ${tmp}/twist_implicit.pc2
                 STDOUT "wrote 1 frames" FILE_SIZE ${tmp}/twist_implicit.pc2:31160)
isoskin_cli_test(deform_params_unknown_key 1 ARGS deform default --method implicit
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_unknown_key.json -o ${tmp}/pk.pc2
                 STDERR "params_unknown_key.json: unknown key 'correction.setp_clamp'" NO_FILE ${tmp}/pk.pc2)
isoskin_cli_test(deform_params_out_of_range 1 ARGS deform default --method implicit
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_out_of_range.json -o ${tmp}/pr.pc2
                 STDERR "params_out_of_range.json: correction.rounds = 0 is out of range" NO_FILE ${tmp}/pr.pc2)

# Bad input files: a clear message naming the file, exit 1, never a crash.
isoskin_cli_test(missing_file 1 ARGS info ${tmp}/missing.glb STDERR "missing.glb: no such file")
isoskin_cli_test(empty_file 1 ARGS info ${tmp}/empty.glb PREPARE empty:${tmp}/empty.glb
                 STDERR "empty.glb: the file is empty")
isoskin_cli_test(random_bytes 1 ARGS info ${tmp}/random.fbx PREPARE random:${tmp}/random.fbx
                 STDERR "random.fbx: cannot read")
isoskin_cli_test(truncated_glb 1 ARGS deform ${tmp}/truncated.glb --method lbs -o ${tmp}/t.pc2
                 PREPARE truncate:${models}/fox/Fox.glb:60000:${tmp}/truncated.glb
                 STDERR "truncated.glb: cannot read" NO_FILE ${tmp}/t.pc2 MODELS)
isoskin_cli_test(anim_without_mesh_joints 1 ARGS info default --anim ${models}/fox/Fox.glb
                 STDERR "Fox.glb: no animation channel names a joint" MODELS)

# Real models.
isoskin_cli_test(info_cesium_json 0 ARGS info ${models}/cesium_man/cesium_man.gltf --json
                 STDOUT "\"renormalised_vertices\": 210.*\"triangles\": 4672" MODELS)
isoskin_cli_test(info_pab_with_anims 0 ARGS info ${models}/pab_generic_man/arnaud.fbx
                 --anim ${models}/pab_generic_man/crossarms.fbx --anim ${models}/pab_generic_man/locomotions.fbx
                 STDOUT "crossarms.*jog.*run.*walk" MODELS)
isoskin_cli_test(deform_pab_walk 0 ARGS deform ${models}/pab_generic_man/arnaud.fbx
                 --anim ${models}/pab_generic_man/locomotions.fbx --clip walk --frames 0:9 --method dqs
                 -o ${tmp}/walk.pc2 FILE_SIZE ${tmp}/walk.pc2:2401232 MODELS)
isoskin_cli_test(deform_mannequiny_run 0 ARGS deform ${models}/mannequiny/mannequiny.glb --clip run_root.001
                 --method lbs -o ${tmp}/run.pc2 STDOUT "wrote 20 frames of 12597 vertices" MODELS)

# Fields: bake, the .vdb file in OpenVDB's own vdb_print, iso-surfaces, bad input.
isoskin_cli_test(bake_help 0 ARGS bake --help STDOUT "--samples.*--per-bone.*--h.*--resolution")
isoskin_cli_test(bake_default 0 ARGS bake default -o ${tmp}/arm.vdb SETUP arm_fields
                 STDOUT "shoulder +51 +1 .*elbow +51 +1 .*kept.*2 fields \\(poisson, resolution 64\\)"
                 STDERR "fit and bake: 100%")
isoskin_cli_test(bake_all_mode 0 ARGS bake default --samples all --h 0.07 --resolution 32
                 -o ${tmp}/arm_all.vdb STDOUT "shoulder +1218 +1 .*elbow +1218 +1 .*\\(all, resolution 32\\)")
# Two dense 4876-unknown HRBF solves: two minutes in Debug and five under ASan, where they test
# nothing the other bakes do not, so the asan stage of packaging/test leaves `heavy` out.
set_tests_properties(cli.bake_all_mode PROPERTIES LABELS "cli;heavy")
isoskin_cli_test(bake_bad_resolution 2 ARGS bake default --resolution 300 -o ${tmp}/bad.vdb
                 STDERR "resolution.*8 to 256" NO_FILE ${tmp}/bad.vdb)
isoskin_cli_test(bake_bad_h 2 ARGS bake default --h 0.6 -o ${tmp}/bad.vdb STDERR "--h")
isoskin_cli_test(bake_bad_params 1 ARGS bake default --params ${tmp}/bad.json -o ${tmp}/bad.vdb
                 PREPARE random:${tmp}/bad.json STDERR "bad.json" NO_FILE ${tmp}/bad.vdb)
isoskin_cli_test(bake_missing_params 1 ARGS bake default --params ${tmp}/none.json -o ${tmp}/bad.vdb
                 STDERR "none.json")
isoskin_cli_test(isosurface_all 0 ARGS isosurface ${tmp}/arm.vdb -o ${tmp}/arm_iso.obj
                 REQUIRES arm_fields STDOUT "shoulder.*elbow.*wrote 2 surfaces")
isoskin_cli_test(isosurface_one_bone 0 ARGS isosurface ${tmp}/arm.vdb --bone elbow -o ${tmp}/elbow.obj
                 REQUIRES arm_fields STDOUT "elbow .*wrote 1 surfaces")
isoskin_cli_test(isosurface_unknown_bone 1 ARGS isosurface ${tmp}/arm.vdb --bone knee -o ${tmp}/k.obj
                 REQUIRES arm_fields STDERR "arm.vdb: no field for bone 'knee' \\(it has: shoulder, elbow\\)"
                 NO_FILE ${tmp}/k.obj)
isoskin_cli_test(isosurface_missing 1 ARGS isosurface ${tmp}/none.vdb -o ${tmp}/n.obj STDERR "none.vdb")
isoskin_cli_test(isosurface_empty 1 ARGS isosurface ${tmp}/empty.vdb -o ${tmp}/n.obj
                 PREPARE empty:${tmp}/empty.vdb STDERR "empty.vdb")
isoskin_cli_test(isosurface_not_vdb 1 ARGS isosurface ${tmp}/random.vdb -o ${tmp}/n.obj
                 PREPARE random:${tmp}/random.vdb STDERR "random.vdb")
isoskin_cli_test(isosurface_truncated 1 ARGS isosurface ${tmp}/trunc.vdb -o ${tmp}/n.obj REQUIRES arm_fields
                 PREPARE truncate:${tmp}/arm.vdb:40000:${tmp}/trunc.vdb STDERR "trunc.vdb" NO_FILE ${tmp}/n.obj)
find_program(VDB_PRINT vdb_print)
if(VDB_PRINT)
  add_test(NAME cli.vdb_print_lists_grids COMMAND ${VDB_PRINT} -l -m ${tmp}/arm.vdb)
  set_tests_properties(cli.vdb_print_lists_grids PROPERTIES LABELS cli FIXTURES_REQUIRED arm_fields
    PASS_REGULAR_EXPRESSION "elbow\\.f.*isoskin_radius.*elbow\\.grad.*shoulder\\.f.*shoulder\\.grad")
else()
  add_test(NAME cli.vdb_print_lists_grids COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: vdb_print absent")
  set_tests_properties(cli.vdb_print_lists_grids PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS cli)
endif()
isoskin_cli_test(bake_cesium_man 0 ARGS bake ${models}/cesium_man/cesium_man.gltf -o ${tmp}/cesium.vdb
                 STDOUT "19 fields" MODELS)
isoskin_cli_test(bake_fox 0 ARGS bake ${models}/fox/Fox.glb -o ${tmp}/fox.vdb STDOUT "20 fields" MODELS
                 SETUP fox_fields)
isoskin_cli_test(bake_mannequiny 0 ARGS bake ${models}/mannequiny/mannequiny.glb -o ${tmp}/mq.vdb
                 STDOUT "45 fields" MODELS)

# Diagnostics and comparison of the implicit correction.
isoskin_cli_test(diagnose_help 0 ARGS diagnose --help STDOUT "--frame.*--csv.*--json")
isoskin_cli_test(diagnose_arm_bend 0 ARGS diagnose default --clip bend --frame last --top 5
                 --csv ${tmp}/diag.csv --json ${tmp}/diag.json
                 STDOUT "clip bend frame 60.*2594 vertices.*contact [1-9].*vertex +bone.*new self-intersecting pairs: base [1-9][0-9]+, corrected 0 .the correction adds 0, removes [1-9][0-9]*, leaves 0.*wrote 2594 rows.*diag.json")
isoskin_cli_test(diagnose_with_fields 0 ARGS diagnose default --clip bend --frame 30 --fields ${tmp}/arm.vdb
                 REQUIRES arm_fields STDOUT "clip bend frame 30.*correction magnitude")
isoskin_cli_test(diagnose_fields_of_another_model 1 ARGS diagnose default --frame 0 --fields ${tmp}/fox.vdb
                 REQUIRES fox_fields MODELS STDERR "fox.vdb: was baked for another model")
isoskin_cli_test(diagnose_bad_frame 1 ARGS diagnose default --clip bend --frame ten STDERR "--frame")
isoskin_cli_test(diagnose_params_unknown_key 1 ARGS diagnose default --frame 0
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_unknown_key.json
                 STDERR "unknown key 'correction.setp_clamp'")
isoskin_cli_test(diagnose_tracking 0 ARGS diagnose default --clip fold --frame 40 --top 3
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_tracking.json
                 STDOUT "clip fold frame 40, implicit from dqs, tracking.*2594 vertices.*contact [1-9]")
isoskin_cli_test(deform_params_bad_mode 1 ARGS deform default --clip fold --method implicit
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_bad_mode.json -o ${tmp}/bm.pc2
                 STDERR "params_bad_mode.json: correction.mode must be \"stateless\" or \"tracking\""
                 NO_FILE ${tmp}/bm.pc2)
isoskin_cli_test(compare_tracking 0 ARGS compare default --clip fold --frames 50:60:10 --methods implicit
                 --params ${CMAKE_CURRENT_SOURCE_DIR}/data/params_tracking.json STDOUT "2 frames.*implicit +2 ")
isoskin_cli_test(compare_arm 0 ARGS compare default --clip bend --frames 30:60:10
                 STDOUT "4 frames.*lbs +4 .*dqs +4 .*deltamush +4 .*implicit +4 ")
isoskin_cli_test(compare_json 0 ARGS compare default --clip bend --frames 60:60 --methods lbs,implicit --json
                 STDOUT "\"method\": \"lbs\".*\"method\": \"implicit\"")
# A stateless method holds still while the pose holds (past the clip's end): no jitter; with two
# frames there is none to measure.
isoskin_cli_test(compare_jitter_hold 0 ARGS compare default --clip bend --frames 60:66 --methods lbs,dqs --json
                 STDOUT "\"max_jitter\": 0\\.0,[^}]*\"method\": \"lbs\"[^}]*}[^}]*\"max_jitter\": 0\\.0,[^}]*\"method\": \"dqs\"")
isoskin_cli_test(compare_jitter_column 0 ARGS compare default --clip bend --frames 0:60:30 --methods lbs
                 STDOUT "jitter +max jit")
isoskin_cli_test(compare_jitter_json 0 ARGS compare default --clip bend --frames 0:60:30 --methods dqs --json
                 STDOUT "\"max_jitter\": 0\\.[0-9]*[1-9].*\"mean_jitter\"")
isoskin_cli_test(compare_jitter_two_frames 0 ARGS compare default --clip bend --frames 0:1 --methods lbs --json
                 STDOUT "\"max_jitter\": null")
isoskin_cli_test(compare_past_the_clip 0 ARGS compare default --clip bend --frames 60:70:10 --methods lbs
                 STDOUT "2 frames" STDERR "clip 'bend' ends at frame 60 at 30 fps; the frames after it hold")
isoskin_cli_test(compare_bad_method 1 ARGS compare default --methods lbs,foo STDERR "unknown method 'foo'")
isoskin_cli_test(compare_no_clip 1 ARGS compare ${models}/pab_generic_man/arnaud.fbx MODELS
                 STDERR "arnaud.fbx: the model has no clip")
isoskin_cli_test(compare_fox 0 ARGS compare ${models}/fox/Fox.glb --clip Run --frames 0:6:3 MODELS
                 STDOUT "implicit +3 ")

# LBS of glTF models against an independent reference written from the glTF spec in plain
# Python (its own parser, sampler and skinning): max difference within 1e-4 of the diagonal.
find_package(Python3 COMPONENTS Interpreter)
set(reference_cases
  "fox/Fox.glb|0|7" "fox/Fox.glb|1|13" "fox/Fox.glb|2|7" "cesium_man/cesium_man.gltf|0|13"
  "mannequiny/mannequiny.glb|5|7" "quaternius_robot/robot.glb|5|13"
  "simple_skin/simple_skin.gltf|0|7" "rigged_simple/rigged_simple.gltf|0|13"
  "mesh2motion_horse/horse-animations.glb|13|13" "mesh2motion_horse/horse-animations.glb|5|40")
foreach(case IN LISTS reference_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 model)
  list(GET parts 1 clip)
  list(GET parts 2 frame)
  get_filename_component(stem ${model} NAME_WE)
  set(name cli.reference_lbs.${stem}.clip${clip}.frame${frame})
  if(NOT IS_DIRECTORY "${models}" OR NOT Python3_Interpreter_FOUND)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: models folder or python3 absent")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS cli)
    continue()
  endif()
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf_reference_skin.py
                   --cli ${cli} --model ${models}/${model} --clip ${clip} --frame ${frame})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endforeach()

# STEP and CUBICSPLINE samplers (read from the file: Assimp 5.2 drops the mode) against the same
# reference, on a generated strip whose keys and tangents differ strongly, between keys.
if(Python3_Interpreter_FOUND)
  foreach(mode STEP CUBICSPLINE)
    add_test(NAME cli.make_sampler_gltf.${mode}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_sampler_gltf.py
                     --interpolation ${mode} -o ${tmp}/sampler_${mode}.gltf)
    set_tests_properties(cli.make_sampler_gltf.${mode} PROPERTIES LABELS cli
                         FIXTURES_SETUP sampler_${mode})
    foreach(frame 4 11 22)
      add_test(NAME cli.reference_lbs.sampler_${mode}.frame${frame}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf_reference_skin.py
                       --cli ${cli} --model ${tmp}/sampler_${mode}.gltf --clip 0 --frame ${frame})
      set_tests_properties(cli.reference_lbs.sampler_${mode}.frame${frame} PROPERTIES LABELS cli
                           FIXTURES_REQUIRED sampler_${mode})
    endforeach()
  endforeach()
endif()

# glTF export: each export is played by the tests' own glTF evaluator (gltf_reference_export.py:
# weights and joint animation, sparse morph targets, skinning) and compared with isoskin's
# frames (1e-6 of the diagonal baked, 1e-4 skinned), then checked by the Khronos glTF-Validator
# (0 errors, 0 warnings). The validator is installed into the build tree by npm on first use.
find_program(NODE_EXECUTABLE NAMES node nodejs)
find_program(NPM_EXECUTABLE npm)
set(validator_dir ${CMAKE_BINARY_DIR}/tests/gltf_validator)
add_test(NAME cli.gltf_validator_setup
         COMMAND ${CMAKE_COMMAND} -DNPM=${NPM_EXECUTABLE} -DDIR=${validator_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/setup_gltf_validator.cmake)
set_tests_properties(cli.gltf_validator_setup PROPERTIES LABELS cli FIXTURES_SETUP gltf_validator
                     SKIP_REGULAR_EXPRESSION "SKIPPED" TIMEOUT 400)
# (Under tracking, the default, every frame up to the last one exported is tracked: the male's
# Sitting is exported to frame 60 of its 250, which keeps the ASan stage's time.)
set(export_cases
  "arm|default|bend|0:60:10|glb" "cesium_man|cesium_man/cesium_man.gltf|0||gltf"
  "fox|fox/Fox.glb|Run|0:34:3|glb" "male|quaternius_smooth_male/Smooth_Male_Casual.fbx|7|0:60:10|glb"
  "no_clip|pab_generic_man/arnaud.fbx|||glb")
foreach(case IN LISTS export_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 stem)
  list(GET parts 1 model)
  list(GET parts 2 clip)
  list(GET parts 3 frames)
  list(GET parts 4 ext)
  if(NOT model STREQUAL "default")
    set(model ${models}/${model})
  endif()
  set(frame_args)
  if(frames)
    set(frame_args --frames ${frames})
  endif()
  if(NOT clip STREQUAL "")
    list(APPEND frame_args --clip ${clip})
  endif()
  foreach(mode baked skinned)
    set(name ${stem}_${mode})
    set(file ${tmp}/export_${name}.${ext})
    if(mode STREQUAL "baked")
      set(tolerance 1e-6)
    else()
      set(tolerance 1e-4)
    endif()
    if(NOT Python3_Interpreter_FOUND OR (NOT stem STREQUAL "arm" AND NOT IS_DIRECTORY "${models}"))
      add_test(NAME cli.gltf_export.${name} COMMAND ${CMAKE_COMMAND} -E echo
               "SKIPPED: python3 or the shared models folder absent")
      set_tests_properties(cli.gltf_export.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS cli)
      continue()
    endif()
    add_test(NAME cli.gltf_export.${name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf_reference_export.py
                     --cli ${cli} --model ${model} ${frame_args} --method implicit
                     --gltf ${mode} --ext ${ext} --tolerance ${tolerance} --keep ${file})
    set_tests_properties(cli.gltf_export.${name} PROPERTIES LABELS cli FIXTURES_SETUP export_${name})
    add_test(NAME cli.gltf_validator.${name}
             COMMAND ${CMAKE_COMMAND} -DNODE=${NODE_EXECUTABLE} -DDIR=${validator_dir}
                     -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js -DFILE=${file}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gltf_validator.cmake)
    set_tests_properties(cli.gltf_validator.${name} PROPERTIES LABELS cli
                         FIXTURES_REQUIRED "gltf_validator;export_${name}"
                         SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
endforeach()

# Bad output: a model without a clip exports its one posed frame; an unwritable folder and a full
# disk are clear errors (exit 1) that leave no file.
isoskin_cli_test(deform_no_clip_glb 0 ARGS deform ${models}/pab_generic_man/arnaud.fbx --method dqs
                 -o ${tmp}/arnaud.glb STDOUT "wrote 1 frames.*clip none.*arnaud.glb: [0-9]+ bytes.*1 morph targets"
                 MODELS)
isoskin_cli_test(deform_unwritable_folder 1 ARGS deform default --method lbs -o /proc/isoskin.glb
                 STDERR "/proc/isoskin.glb: cannot create the output file" NO_FILE /proc/isoskin.glb)
foreach(kind glb:baked gltf:skinned mdd:baked)
  string(REPLACE ":" ";" k ${kind})
  list(GET k 0 ext)
  list(GET k 1 mode)
  add_test(NAME cli.deform_full_disk_${ext}
           COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DDIR=${tmp}/tiny_${ext} -DOUT=arm.${ext}
                   "-DEXTRA=--gltf|${mode}" -P ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.cmake)
  set_tests_properties(cli.deform_full_disk_${ext} PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "SKIPPED")
endforeach()
# Writers under failure (a read-only folder, a full disk, Ctrl-C, a device as output): exit 1
# or 130, the reason named, nothing left behind, for PC2 and OBJ frames.
add_test(NAME cli.writer_failures
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/writer_failures.sh ${cli} ${tmp}/writers)
set_tests_properties(cli.writer_failures PROPERTIES LABELS cli TIMEOUT 300)

# The import sandbox's abort, crash and limit paths are tested with stand-in workers
# (tests/unit/rig/import_sandbox_test.cpp), and on files that make Assimp itself abort or
# allocate without end: each is rebuilt here from a shared model by a recipe
# (tests/data/fuzz/README.md), since the repository keeps no copy of a shared model.
function(isoskin_sandbox_input name)
  if(IS_DIRECTORY "${models}" AND Python3_Interpreter_FOUND)
    add_test(NAME cli.sandbox_derive_${name}
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/data/fuzz/derive_input.py
                     ${PROJECT_SOURCE_DIR}/tests/data/fuzz/sandbox/${name}.json ${models}
                     ${tmp}/${name}.dae)
    set_tests_properties(cli.sandbox_derive_${name} PROPERTIES LABELS cli FIXTURES_SETUP ${name}
                         PASS_REGULAR_EXPRESSION "wrote .*${name}")
  endif()
endfunction()
isoskin_sandbox_input(collada_assert_1743)
isoskin_cli_test(sandbox_collada_assert 1 ARGS deform ${tmp}/collada_assert_1743.dae --method lbs
                 -o ${tmp}/assert.pc2 MODELS REQUIRES collada_assert_1743 NO_FILE ${tmp}/assert.pc2
                 STDERR "collada_assert_1743.dae: the importer \\(Assimp\\) gave up on the file and aborted: ai_assert failure in ./code/AssetLib/Collada/ColladaLoader.cpp\\(1743\\): pos < pData.mValues.size\\(\\)")
isoskin_sandbox_input(collada_runaway_allocation)
isoskin_cli_test(sandbox_collada_runaway 1 ARGS info ${tmp}/collada_runaway_allocation.dae
                 --import-memory 256 MODELS REQUIRES collada_runaway_allocation
                 STDERR "collada_runaway_allocation.dae: reading it needs more memory than the import limit of 256 MiB")
isoskin_cli_test(import_memory_option 2 ARGS info default --import-memory 1 STDERR "import-memory")
isoskin_cli_test(import_seconds_option 2 ARGS info default --import-seconds 0 STDERR "import-seconds")
# Fuzz findings in isoskin's own loaders, fixed (tests/data/fuzz/README.md).
set(fuzz_data ${PROJECT_SOURCE_DIR}/tests/data/fuzz)
isoskin_cli_test(fuzz_params_number_out_of_range 1 ARGS bake default
                 --params ${fuzz_data}/params/number_out_of_range.json -o ${tmp}/nr.vdb NO_FILE ${tmp}/nr.vdb
                 STDERR "number_out_of_range.json: not valid JSON: .*number overflow parsing '1e999'")
# Only the import worker parses a .vdb (loadFieldsIsolated): the 103 TB it declares is the
# worker's out-of-memory (under ASan, its allocation-size-too-big report).
isoskin_cli_test(fuzz_fields_impossible_size 1 ARGS diagnose default --frame 0
                 --fields ${fuzz_data}/fields/impossible_blosc_size.vdb
                 STDERR "impossible_blosc_size.vdb: (reading it needs more memory than the import limit|the import worker failed|the fields reader \\(OpenVDB\\))")
# A raw block declared longer than its leaf buffer: OpenVDB reads it before checking its length
# (a heap overflow) and the worker dies of it (under ASan it reports the overflow and exits 1).
isoskin_cli_test(fuzz_fields_overlong_raw_block 1 ARGS isosurface
                 ${fuzz_data}/sandbox/blosc_overlong_raw_block.vdb -o ${tmp}/orb.obj
                 NO_FILE ${tmp}/orb.obj
                 STDERR "blosc_overlong_raw_block.vdb: (the fields reader \\(OpenVDB\\) (gave up on the file and aborted|crashed)|the import worker failed)")
