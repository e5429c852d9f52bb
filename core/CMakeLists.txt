# isoskin_core: the engine. No Qt and no VTK here.
add_library(isoskin_core
  base/params.cpp
  rig/animation.cpp
  rig/default_rig.cpp
  rig/gltf_preflight.cpp
  rig/import_sandbox.cpp
  rig/import_worker.cpp
  rig/pose.cpp
  rig/rig.cpp
  rig/rig_import.cpp
  rig/rig_info.cpp
  rig/rig_serial.cpp
  rig/subdivide.cpp
  rig/transform.cpp
  rig/vertex_normals.cpp
  rig/weights.cpp
  rig/weld.cpp
  skinning/deform_sequence.cpp
  skinning/deformer.cpp
  skinning/delta_mush.cpp
  skinning/skinning.cpp
  fields/bone_field.cpp
  fields/bone_samples.cpp
  fields/bones.cpp
  fields/field_bake.cpp
  fields/field_io.cpp
  fields/fit_and_bake.cpp
  fields/hrbf.cpp
  fields/iso_surface.cpp
  fields/poisson_subset.cpp
  fields/rest_fit.cpp
  implicit/correction_report.cpp
  implicit/field_composition.cpp
  implicit/global_field.cpp
  implicit/implicit_deformer.cpp
  implicit/mean_value_weights.cpp
  quality/quality_metrics.cpp
  quality/triangle_bvh.cpp
  io/atomic_file.cpp
  io/frame_range.cpp
  io/frame_sink.cpp
  io/obj_sequence_writer.cpp
  io/pc2_writer.cpp
)
add_library(isoskin::core ALIAS isoskin_core)
target_include_directories(isoskin_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(isoskin_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen TBB::tbb assimp::assimp OpenVDB::openvdb isoskin_warnings)
# `#pragma omp simd` in the hot loops (HRBF evaluation) vectorises reductions without
# -ffast-math and without the OpenMP runtime.
target_compile_options(isoskin_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fopenmp-simd>)
# Where loadRigIsolated finds the import worker when it is not beside the program (tests).
set_property(SOURCE rig/import_sandbox.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ISOSKIN_IMPORT_WORKER_BUILD_PATH="${PROJECT_BINARY_DIR}/app/isoskin-import")
