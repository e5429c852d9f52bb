# libFuzzer harnesses (the `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined). Each
# takes a corpus folder; packaging/fuzz runs them. The seed corpus is made here, at configure
# time, from the shared models and the test parameters (never copied into the repository);
# the fields seed is baked at build time by make_fields_seed.

set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(REMOVE_RECURSE ${fuzz_corpus}/seed)
file(MAKE_DIRECTORY ${fuzz_corpus}/seed/import ${fuzz_corpus}/seed/params ${fuzz_corpus}/seed/fields)
# Models up to 1 MB (the fuzzer's -max_len in packaging/fuzz): larger ones make each run slow.
file(GLOB_RECURSE fuzz_models ${ISOSKIN_MODELS_DIR}/*.gltf ${ISOSKIN_MODELS_DIR}/*.glb
     ${ISOSKIN_MODELS_DIR}/*.fbx ${ISOSKIN_MODELS_DIR}/*.dae)
foreach(m ${fuzz_models})
  file(SIZE ${m} bytes)
  if(bytes LESS_EQUAL 1100000)
    file(COPY ${m} DESTINATION ${fuzz_corpus}/seed/import)
  endif()
endforeach()
if(NOT fuzz_models)
  message(WARNING "fuzz: no shared models in ${ISOSKIN_MODELS_DIR}; the import seed corpus is empty")
endif()
file(GLOB fuzz_params ${PROJECT_SOURCE_DIR}/tests/cli/data/*.json)
file(COPY ${fuzz_params} DESTINATION ${fuzz_corpus}/seed/params)

function(isoskin_fuzzer name)
  add_executable(${name} ${ARGN} allocation_cap.cpp)
  target_link_libraries(${name} PRIVATE isoskin::core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

isoskin_fuzzer(import_fuzzer import_fuzzer.cpp assimp_assert_hook.cpp)
# Export the hook so that libassimp's PLT calls bind to it.
target_link_options(import_fuzzer PRIVATE
                    -Wl,--export-dynamic-symbol=_ZN6Assimp17aiAssertViolationEPKcS1_i)
isoskin_fuzzer(params_fuzzer params_fuzzer.cpp)
isoskin_fuzzer(fields_fuzzer fields_fuzzer.cpp)

add_executable(make_fields_seed make_fields_seed.cpp)
target_link_libraries(make_fields_seed PRIVATE isoskin::core)
add_custom_command(OUTPUT ${fuzz_corpus}/seed/fields/arm.vdb
                   COMMAND make_fields_seed ${fuzz_corpus}/seed/fields/arm.vdb
                   DEPENDS make_fields_seed COMMENT "Baking the fields fuzzer's seed")
add_custom_target(fuzz_fields_seed ALL DEPENDS ${fuzz_corpus}/seed/fields/arm.vdb)
add_custom_target(fuzzers DEPENDS import_fuzzer params_fuzzer fields_fuzzer fuzz_fields_seed)
