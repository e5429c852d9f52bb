# Blender interop (label interop): runs only where Debian's `blender` (3.4) is installed, with
# python3-numpy for its glTF importer; otherwise each test says SKIPPED. See README "Blender".
#   ctest --preset dev -L interop
find_program(BLENDER_EXECUTABLE blender)
set(cli $<TARGET_FILE:isoskin-cli>)
set(models ${ISOSKIN_MODELS_DIR})
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

# isoskin_interop_test(NAME MODEL CLIP FRAMES KIND [ARGS -Dkey=value...])
function(isoskin_interop_test name model clip frames kind)
  set(test interop.${name})
  if(NOT BLENDER_EXECUTABLE OR (NOT model STREQUAL "default" AND NOT IS_DIRECTORY "${models}"))
    add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: blender is not installed (apt-get install --no-install-recommends blender python3-numpy) or the models folder is absent")
    set_tests_properties(${test} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS interop)
    return()
  endif()
  if(NOT model STREQUAL "default")
    set(model ${models}/${model})
  endif()
  add_test(NAME ${test}
           COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DBLENDER=${BLENDER_EXECUTABLE}
                   -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/blender_compare.py -DDIR=${scratch}
                   -DNAME=${name} -DMODEL=${model} -DCLIP=${clip} -DFRAMES=${frames}
                   -DKIND=${kind} -DTOL=1e-5 ${ARGN}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.cmake)
  set_tests_properties(${test} PROPERTIES LABELS interop SKIP_REGULAR_EXPRESSION "SKIPPED"
                       TIMEOUT 600)
endfunction()

set(cases "arm|default|bend|0:60:5" "cesium_man|cesium_man/cesium_man.gltf|0|0:60:5"
          "fox|fox/Fox.glb|Run|0:34:2" "male|quaternius_smooth_male/Smooth_Male_Casual.fbx|7|0:250:10")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" p "${case}")
  list(GET p 0 stem)
  list(GET p 1 model)
  list(GET p 2 clip)
  list(GET p 3 frames)
  # Blender's glTF importer on isoskin's glb: morph targets (and the skin) played by Blender.
  isoskin_interop_test(${stem}_glb_baked ${model} ${clip} ${frames} baked)
  isoskin_interop_test(${stem}_glb_skinned ${model} ${clip} ${frames} skinned)
  # PC2 and MDD in the Mesh Cache modifier on that import, model axes: forward +Z, up -Y.
  isoskin_interop_test(${stem}_pc2 ${model} ${clip} ${frames} pc2 -DFORWARD=POS_Z -DUP=NEG_Y)
  isoskin_interop_test(${stem}_mdd ${model} ${clip} ${frames} mdd -DFORWARD=POS_Z -DUP=NEG_Y)
endforeach()
# --cache-axes blender: the modifier's default axes.
isoskin_interop_test(arm_pc2_blender_axes default bend 0:60:5 pc2 -DAXES=blender)
isoskin_interop_test(male_mdd_blender_axes quaternius_smooth_male/Smooth_Male_Casual.fbx 7 0:250:25 mdd
                     -DAXES=blender)
# The cache on Blender's import of the source glTF (the mesh under its armature, turned 90
# degrees about x by the importer): forward -Y, up -Z.
isoskin_interop_test(cesium_man_source_pc2 cesium_man/cesium_man.gltf 0 0:60:1 pc2 -DFORWARD=NEG_Y
                     -DUP=NEG_Z -DIMPORT=${models}/cesium_man/cesium_man.gltf)
isoskin_interop_test(cesium_man_source_mdd cesium_man/cesium_man.gltf 0 10:50:4 mdd -DFORWARD=NEG_Y
                     -DUP=NEG_Z -DIMPORT=${models}/cesium_man/cesium_man.gltf)
