find_package(benchmark REQUIRED)
add_executable(isoskin_bench skinning_bench.cpp)
target_link_libraries(isoskin_bench PRIVATE isoskin::core benchmark::benchmark TBB::tbb isoskin_warnings)
target_compile_definitions(isoskin_bench PRIVATE ISOSKIN_MODELS_DIR="${ISOSKIN_MODELS_DIR}")

add_executable(isoskin_fields_bench fields_bench.cpp)
target_link_libraries(isoskin_fields_bench PRIVATE isoskin::core benchmark::benchmark isoskin_warnings)
target_compile_definitions(isoskin_fields_bench PRIVATE ISOSKIN_MODELS_DIR="${ISOSKIN_MODELS_DIR}")

add_executable(isoskin_import_bench import_bench.cpp)
target_link_libraries(isoskin_import_bench PRIVATE isoskin::core benchmark::benchmark isoskin_warnings)
target_compile_definitions(isoskin_import_bench PRIVATE ISOSKIN_MODELS_DIR="${ISOSKIN_MODELS_DIR}")
add_dependencies(isoskin_import_bench isoskin-import)
