#include "isoskin/skinning/skinning.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"

namespace isoskin {
namespace {

std::vector<glm::vec3> skin(const Rig& rig, const Pose& pose, bool dqs) {
  std::vector<glm::vec3> out;
  (dqs ? skinDqs : skinLbs)(rig, skinningMatrices(rig, pose), out);
  return out;
}

/// Mean distance from the z axis of the arm's elbow ring (ring 40, at z = 5).
double elbowRingRadius(const std::vector<glm::vec3>& p) {
  double r = 0.0;
  for (size_t i = 40 * 32; i < 41 * 32; ++i)
    r += std::hypot(p[i].x, p[i].y);
  return r / 32.0;
}

TEST(Skinning, BindPoseReproducesTheRestPositions) {
  const Rig rig = makeArmRig();
  const std::vector<glm::mat4> identity(rig.joints.size(), glm::mat4(1.0f));
  std::vector<glm::vec3> lbs, dqs;
  skinLbs(rig, identity, lbs);
  skinDqs(rig, identity, dqs);
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    EXPECT_NEAR(glm::length(lbs[v] - rig.restPositions[v]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(dqs[v] - rig.restPositions[v]), 0.0f, 1e-6f);
  }
}

TEST(Skinning, SingleInfluenceVerticesMoveRigidly) {
  const Rig rig = makeArmRig();
  Pose pose = restPose(rig);
  applyRotations(rig, parseJointRotations(rig, {"elbow=73,10,-20", "shoulder=0,30,0"}), pose);
  const std::vector<glm::mat4> s = skinningMatrices(rig, pose);
  const std::vector<glm::vec3> lbs = skin(rig, pose, false), dqs = skin(rig, pose, true);
  const SparseWeights& w = rig.weights;
  size_t single = 0;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    if (w.influenceCount(v) != 1) continue;
    ++single;
    const glm::vec3 rigid =
        glm::vec3(s[w.joints[w.offsets[v]]] * glm::vec4(rig.restPositions[v], 1));
    EXPECT_EQ(lbs[v], rigid);
    // LBS and DQS agree for single influences (float rounding of the dual quaternion only).
    EXPECT_NEAR(glm::length(dqs[v] - rigid), 0.0f, 1e-5f) << "vertex " << v;
  }
  EXPECT_GT(single, 2000u);
  // Rigid: distances between single-influence vertices of one bone are kept.
  EXPECT_NEAR(glm::distance(lbs[2593], lbs[80 * 32]),
              glm::distance(rig.restPositions[2593], rig.restPositions[80 * 32]), 1e-5f);
}

TEST(Skinning, TwistAt180CollapsesLbsButNotDqs) {
  const Rig rig = makeArmRig();
  const AnimationClip& twist = rig.clips[static_cast<size_t>(rig.findClip("twist"))];
  const Pose pose = clipPose(rig, twist, twist.duration);
  const double lbs = elbowRingRadius(skin(rig, pose, false));
  const double dqs = elbowRingRadius(skin(rig, pose, true));
  // Blender 3.4 on the same arm: LBS radius 0, DQS radius 1.0.
  RecordProperty("lbs_elbow_radius", std::to_string(lbs));
  RecordProperty("dqs_elbow_radius", std::to_string(dqs));
  std::printf("twist 180: elbow ring radius LBS %.6f, DQS %.6f\n", lbs, dqs);
  EXPECT_LT(lbs, 1e-5);
  EXPECT_NEAR(dqs, 1.0, 1e-4);
}

TEST(Skinning, DqsHandlesScaledJoints) {
  const Rig rig = makeArmRig();
  // The whole arm scaled by 2 about the origin: every vertex doubles, LBS and DQS alike.
  std::vector<glm::mat4> s(rig.joints.size(), glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
  std::vector<glm::vec3> dqs;
  skinDqs(rig, s, dqs);
  for (size_t v = 0; v < rig.vertexCount(); v += 97)
    EXPECT_NEAR(glm::length(dqs[v] - 2.0f * rig.restPositions[v]), 0.0f, 1e-5f);
}

TEST(Skinning, BendKeepsDqsVolumeNearerThanLbs) {
  // Not a quality gate (that is the deformer's), only that the two methods differ the known way:
  // at 120 degrees the LBS elbow ring shrinks towards the joint more than the DQS one.
  const Rig rig = makeArmRig();
  const Pose pose = clipPose(rig, rig.clips[0], rig.clips[0].duration);
  const auto lbs = skin(rig, pose, false), dqs = skin(rig, pose, true);
  double dl = 0, dd = 0;
  const glm::vec3 elbow(0, 0, 5);
  for (size_t i = 40 * 32; i < 41 * 32; ++i) {
    dl += glm::distance(lbs[i], elbow);
    dd += glm::distance(dqs[i], elbow);
  }
  EXPECT_LT(dl, dd);
}

TEST(Skinning, DqsTransformsAreSkinDqsAndInvert) {
  const Rig rig = makeArmRig();
  for (const float scale : {1.0f, 1.5f}) {  // rigid, then scaled joints (the two-phase blend)
    Pose pose = restPose(rig);
    pose.local[1].rotation = glm::angleAxis(glm::radians(100.0f), glm::vec3(1, 0, 0));
    pose.local[1].scale = glm::vec3(scale);
    const std::vector<glm::mat4> s = skinningMatrices(rig, pose);
    std::vector<glm::vec3> dqs;
    skinDqs(rig, s, dqs);
    std::vector<BlendedTransform> t;
    dqsTransforms(rig, s, t);
    ASSERT_EQ(t.size(), rig.vertexCount());
    for (size_t v = 0; v < t.size(); ++v) {
      const glm::vec3 y = t[v].apply(rig.restPositions[v]);
      ASSERT_EQ(y, dqs[v]) << v;  // the very blend skinDqs applies, to the bit
      ASSERT_LT(glm::distance(t[v].applyInverse(y), rig.restPositions[v]), 1e-5f) << v;
    }
  }
}

}  // namespace
}  // namespace isoskin
