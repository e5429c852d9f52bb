#include "isoskin/rig/default_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "isoskin/rig/pose.h"

namespace isoskin {
namespace {

TEST(DefaultRig, HasTheSpecifiedCylinder) {
  const Rig rig = makeArmRig();
  EXPECT_EQ(rig.vertexCount(), 2594u);  // 81 rings x 32 + 2 centres
  EXPECT_EQ(rig.triangles.size(), 80u * 32u * 2u + 2u * 32u);
  EXPECT_EQ(rig.welding.weldedCount, 2594u);
  for (int k = 0; k < 81; ++k)
    for (int i = 0; i < 32; ++i) {
      const glm::vec3 p = rig.restPositions[static_cast<size_t>(k * 32 + i)];
      EXPECT_NEAR(std::hypot(p.x, p.y), 1.0f, 1e-6f);
      EXPECT_NEAR(p.z, 10.0f * k / 80.0f, 1e-5f);
    }
  EXPECT_EQ(rig.restPositions[2592], glm::vec3(0, 0, 0));
  EXPECT_EQ(rig.restPositions[2593], glm::vec3(0, 0, 10));
}

TEST(DefaultRig, TrianglesFaceOutward) {
  const Rig rig = makeArmRig();
  double volume = 0.0;  // divergence theorem: positive for outward orientation
  for (const glm::uvec3& t : rig.triangles) {
    const glm::dvec3 a(rig.restPositions[t.x]), b(rig.restPositions[t.y]),
        c(rig.restPositions[t.z]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  // A 32-gon prism of circumradius 1 and height 10.
  const double expected = 10.0 * 0.5 * 32 * std::sin(2 * M_PI / 32);
  EXPECT_NEAR(volume, expected, 1e-3);
}

TEST(DefaultRig, JointsAndSmoothstepWeights) {
  const Rig rig = makeArmRig();
  ASSERT_EQ(rig.joints.size(), 3u);
  EXPECT_EQ(rig.joints[0].name, "shoulder");
  EXPECT_EQ(rig.joints[1].parent, 0);
  EXPECT_EQ(rig.joints[2].parent, 1);
  EXPECT_NEAR(glm::inverse(rig.joints[1].inverseBind)[3].z, 5.0f, 1e-6f);
  EXPECT_NEAR(glm::inverse(rig.joints[2].inverseBind)[3].z, 10.0f, 1e-6f);
  const SparseWeights& w = rig.weights;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    const float z = rig.restPositions[v].z;
    const float t = glm::clamp((z - 4.0f) / 2.0f, 0.0f, 1.0f);
    const float lower = t * t * (3 - 2 * t);
    float got = 0.0f, sum = 0.0f;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
      sum += w.weights[k];
      if (w.joints[k] == 1) got = w.weights[k];
      EXPECT_NE(w.joints[k], 2u);  // the wrist carries nothing
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
    EXPECT_NEAR(got, lower, 1e-6f) << "vertex " << v << " z " << z;
  }
}

TEST(DefaultRig, ClipsBendAndTwistTheElbow) {
  const Rig rig = makeArmRig();
  ASSERT_EQ(rig.findClip("bend"), 0);
  ASSERT_EQ(rig.findClip("twist"), 1);
  const AnimationClip& bend = rig.clips[0];
  const glm::quat end = bend.channels[0].rotation.values.back();
  EXPECT_NEAR(glm::degrees(glm::angle(end)), 120.0f, 1e-3f);
  EXPECT_NEAR(glm::axis(end).x, 1.0f, 1e-5f);
  const glm::quat twist = rig.clips[1].channels[0].rotation.values.back();
  EXPECT_NEAR(glm::degrees(glm::angle(twist)), 180.0f, 1e-3f);
  EXPECT_NEAR(std::abs(glm::axis(twist).z), 1.0f, 1e-5f);
}

TEST(DefaultRig, FoldClipFoldsTheElbowTo165Degrees) {
  const Rig rig = makeArmRig();
  ASSERT_EQ(rig.findClip("fold"), 2);
  const AnimationClip& fold = rig.clips[2];
  EXPECT_FLOAT_EQ(fold.duration, 2.0f);
  ASSERT_EQ(fold.channels.size(), 1u);
  EXPECT_EQ(fold.channels[0].node, rig.joints[1].node);
  // Linear in time: 82.5 degrees a second about +x.
  for (const float seconds : {0.0f, 0.6f, 1.2f, 2.0f}) {
    const glm::quat q =
        clipPose(rig, fold, seconds).local[static_cast<size_t>(rig.joints[1].node)].rotation;
    EXPECT_NEAR(glm::degrees(glm::angle(q)), 82.5f * seconds, 1e-2f) << seconds;
    if (seconds > 0.0f) {
      EXPECT_NEAR(glm::axis(q).x, 1.0f, 1e-5f);
    }
  }
}

TEST(DefaultRig, ParametersChangeTheMesh) {
  ArmRigParams p;
  p.rings = 11;
  p.segments = 8;
  p.radius = 2.0f;
  const Rig rig = makeArmRig(p);
  EXPECT_EQ(rig.vertexCount(), 11u * 8u + 2u);
  EXPECT_NEAR(glm::length(glm::vec2(rig.restPositions[3])), 2.0f, 1e-6f);
  p.segments = 2;
  EXPECT_THROW(makeArmRig(p), std::exception);
}

}  // namespace
}  // namespace isoskin
