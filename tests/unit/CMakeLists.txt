find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(isoskin_unit_tests
  base/params_test.cpp
  rig/animation_test.cpp
  rig/clip_lookup_test.cpp
  rig/default_rig_test.cpp
  rig/gltf_samplers_test.cpp
  rig/gltf_preflight_test.cpp
  rig/import_sandbox_test.cpp
  rig/pose_test.cpp
  rig/pose_interpolation_test.cpp
  rig/rest_mesh_test.cpp
  rig/rig_import_bad_input_test.cpp
  rig/rig_import_test.cpp
  rig/source_surface_test.cpp
  rig/rig_serial_test.cpp
  rig/subdivide_test.cpp
  rig/weights_test.cpp
  rig/weld_test.cpp
  skinning/delta_mush_test.cpp
  skinning/skinning_test.cpp
  fields/bone_samples_test.cpp
  fields/bones_test.cpp
  fields/field_bake_test.cpp
  fields/field_bound_test.cpp
  fields/hrbf_test.cpp
  fields/poisson_subset_test.cpp
  fields/rest_fit_test.cpp
  implicit/arap_target_test.cpp
  implicit/edge_restoration_test.cpp
  implicit/correction_report_test.cpp
  implicit/displacement_smoothing_test.cpp
  implicit/fold_relaxation_test.cpp
  implicit/intersection_guard_test.cpp
  implicit/side_repair_test.cpp
  implicit/spike_smoothing_test.cpp
  implicit/crossing_push_test.cpp
  implicit/volume_guard_test.cpp
  implicit/field_composition_test.cpp
  implicit/implicit_deformer_test.cpp
  implicit/implicit_models_test.cpp
  implicit/iso_tracker_test.cpp
  implicit/iso_tracker_fold_test.cpp
  implicit/mean_value_weights_test.cpp
  quality/quality_metrics_test.cpp
  quality/triangle_bvh_test.cpp
  io/frame_range_test.cpp
  io/frame_sink_test.cpp
  io/gltf_writer_test.cpp
)
target_link_libraries(isoskin_unit_tests PRIVATE isoskin::core Eigen3::Eigen GTest::gtest GTest::gtest_main
                                                 TBB::tbb isoskin_warnings)
# Shared test helpers (test_models.h, synthetic_gltf.h, analytic_samples.h) sit at the root.
target_include_directories(isoskin_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(isoskin_unit_tests PRIVATE
  ISOSKIN_MODELS_DIR="${ISOSKIN_MODELS_DIR}")
# The import sandbox's tests start the worker from the build tree.
add_dependencies(isoskin_unit_tests isoskin-import)
gtest_discover_tests(isoskin_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
