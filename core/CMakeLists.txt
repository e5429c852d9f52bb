# isoskin_core: the engine. No Qt and no VTK here.
# OpenMesh (Debian libopenmesh-dev): the rest mesh's half-edge TriMesh, private to rig/.
find_package(OpenMesh REQUIRED CONFIG)

add_library(isoskin_core
  base/params.cpp
  rig/animation.cpp
  rig/assimp_clips.cpp
  rig/assimp_scene.cpp
  rig/default_rig.cpp
  rig/gltf_file.cpp
  rig/gltf_preflight.cpp
  rig/gltf_samplers.cpp
  rig/half_edge_mesh.cpp
  rig/import_sandbox.cpp
  rig/import_worker.cpp
  rig/pose.cpp
  rig/pose_interpolation.cpp
  rig/rest_mesh.cpp
  rig/rig.cpp
  rig/rig_import.cpp
  rig/rig_info.cpp
  rig/source_surface_import.cpp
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
  fields/field_bound.cpp
  fields/field_io.cpp
  fields/fit_and_bake.cpp
  fields/hrbf.cpp
  fields/iso_surface.cpp
  fields/poisson_subset.cpp
  fields/rest_fit.cpp
  implicit/contact_smoothing.cpp
  implicit/contact_surface.cpp
  implicit/shown_smoothing.cpp
  implicit/side_repair.cpp
  implicit/crossing_push.cpp
  implicit/spike_smoothing.cpp
  implicit/arap_target.cpp
  implicit/correction_report.cpp
  implicit/displacement_smoothing.cpp
  implicit/edge_restoration.cpp
  implicit/field_composition.cpp
  implicit/fold_relaxation.cpp
  implicit/global_field.cpp
  implicit/implicit_deformer.cpp
  implicit/tangential_relaxation.cpp
  implicit/intersection_guard.cpp
  implicit/iso_tracker.cpp
  implicit/mean_value_weights.cpp
  implicit/new_crossings.cpp
  implicit/rest_edges.cpp
  implicit/skin_binding.cpp
  implicit/volume_guard.cpp
  quality/quality_metrics.cpp
  quality/triangle_bvh.cpp
  io/atomic_file.cpp
  io/frame_range.cpp
  io/frame_normals.cpp
  io/frame_sink.cpp
  io/gltf_builder.cpp
  io/gltf_skin.cpp
  io/gltf_writer.cpp
  io/obj_sequence_writer.cpp
  io/point_cache_writer.cpp
  io/cache_axes.cpp
)
add_library(isoskin::core ALIAS isoskin_core)
target_include_directories(isoskin_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(isoskin_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen TBB::tbb assimp::assimp OpenVDB::openvdb OpenMeshCore isoskin_warnings)
# `#pragma omp simd` in the hot loops (HRBF evaluation) vectorises reductions without
# -ffast-math and without the OpenMP runtime.
target_compile_options(isoskin_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fopenmp-simd>)
# GCC 12 inlines OpenMesh's property push_back of a default (uninitialised) VectorT into
# std::vector and warns maybe-uninitialized there: a false positive in the library's headers.
set_source_files_properties(rig/half_edge_mesh.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# Where loadRigIsolated finds the import worker when it is not beside the program (tests).
set_property(SOURCE rig/import_sandbox.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ISOSKIN_IMPORT_WORKER_BUILD_PATH="${PROJECT_BINARY_DIR}/app/isoskin-import")
