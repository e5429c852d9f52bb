// glTF samplers read from the file (STEP, CUBICSPLINE), against the spec's formulas.
#include "isoskin/rig/gltf_samplers.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig_import.h"
#include "synthetic_gltf.h"
#include "test_models.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;

Rig importSynthetic(const char* mode, ImportReport& report) {
  const fs::path dir = fs::temp_directory_path() / "isoskin_gltf_samplers_test";
  fs::create_directories(dir);
  test::SyntheticGltf o;
  o.interpolation = mode;
  return importRig(test::writeSyntheticGltf((dir / (std::string(mode) + ".gltf")).string(), o),
                   report);
}

const Transform& tipAt(const Rig& rig, float t, Pose& pose) {
  pose = clipPose(rig, rig.clips.at(0), t);
  return pose.local[static_cast<size_t>(rig.findNode("tip"))];
}

TEST(GltfSamplers, StepHoldsEachKeyUntilTheNext) {
  ImportReport report;
  const Rig rig = importSynthetic("STEP", report);
  for (const std::string& w : report.warnings)
    EXPECT_EQ(w.find("STEP"), std::string::npos) << w;
  Pose pose;
  const Transform& mid = tipAt(rig, 0.75f, pose);
  EXPECT_NEAR(glm::length(mid.translation - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(std::abs(mid.rotation.w), 1.0f, 1e-6f);
  const Transform& end = tipAt(rig, 1.0f, pose);
  EXPECT_NEAR(glm::length(end.translation - glm::vec3(0.5f, 2, 0)), 0.0f, 1e-6f);
}

TEST(GltfSamplers, LinearStaysLinear) {
  ImportReport report;
  const Rig rig = importSynthetic("LINEAR", report);
  Pose pose;
  const Transform& mid = tipAt(rig, 0.5f, pose);
  EXPECT_NEAR(glm::length(mid.translation - glm::vec3(0.25f, 1.5f, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::angle(mid.rotation), glm::radians(45.0f), 1e-5f);
}

/// glTF 2.0 appendix C, in double: the Hermite spline over one key interval of length td.
double hermite(double v0, double b0, double v1, double a1, double s, double td) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
         td * (s3 - s2) * a1;
}

TEST(GltfSamplers, CubicSplineIsTheSpecsHermiteSpline) {
  ImportReport report;
  const Rig rig = importSynthetic("CUBICSPLINE", report);
  Pose pose;
  for (float t : {0.25f, 0.5f, 0.9f}) {
    const Transform& tip = tipAt(rig, t, pose);
    const float* k = test::syntheticTranslationKeys();
    for (int c = 0; c < 3; ++c) {
      const double expected = hermite(k[c], test::syntheticTangents(0)[11 + c], k[3 + c],
                                      test::syntheticTangents(1)[8 + c], t, 1.0);
      EXPECT_NEAR(tip.translation[c], expected, 1e-5) << "t " << t << " component " << c;
    }
    const float* q = test::syntheticRotationKeys();
    double r[4], len = 0;
    for (int c = 0; c < 4; ++c) {
      r[c] = hermite(q[c], test::syntheticTangents(0)[4 + c], q[4 + c],
                     test::syntheticTangents(1)[c], t, 1.0);
      len += r[c] * r[c];
    }
    len = std::sqrt(len);
    const glm::quat& got = tip.rotation;  // (w, x, y, z); the file's order is (x, y, z, w)
    EXPECT_NEAR(got.x, r[0] / len, 1e-5);
    EXPECT_NEAR(got.y, r[1] / len, 1e-5);
    EXPECT_NEAR(got.z, r[2] / len, 1e-5);
    EXPECT_NEAR(got.w, r[3] / len, 1e-5);
  }
  // Assimp alone reads the six output elements as keys: the mid value would be a tangent.
  EXPECT_GT(tipAt(rig, 0.5f, pose).translation.y, 1.0f);
}

TEST(GltfSamplers, HorseWalkReadsItsStepSamplers) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("mesh2motion_horse/horse-animations.glb"), report);
  const int walk = rig.findClip("Walk");
  ASSERT_GE(walk, 0);
  const AnimationClip& clip = rig.clips[static_cast<size_t>(walk)];
  size_t step = 0, linear = 0;
  for (const NodeChannel& ch : clip.channels) {
    for (Interpolation m :
         {ch.translation.interpolation, ch.rotation.interpolation, ch.scale.interpolation})
      (m == Interpolation::Step ? step : linear) += 1;
  }
  EXPECT_EQ(step, 73u);  // the file's STEP samplers (SOURCE.md), all on nodes of the skin
  EXPECT_EQ(linear, 95u);
  EXPECT_NEAR(clip.duration, 0.9666666f, 1e-5f);
}

}  // namespace
}  // namespace isoskin
