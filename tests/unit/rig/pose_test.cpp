#include "isoskin/rig/pose.h"

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

TEST(Pose, GlobalTransformsChainThroughParents) {
  const Rig rig = makeArmRig();
  Pose pose = restPose(rig);
  applyRotations(rig, parseJointRotations(rig, {"elbow=90,0,0"}), pose);
  const std::vector<glm::mat4> g = globalTransforms(rig, pose);
  // The elbow stays at z = 5; the wrist swings from (0, 0, 10) to (0, -5, 5) about +x.
  EXPECT_NEAR(glm::length(glm::vec3(g[1][3]) - glm::vec3(0, 0, 5)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(glm::vec3(g[2][3]) - glm::vec3(0, -5, 5)), 0.0f, 1e-5f);
}

TEST(Pose, RestPoseOfTheArmIsItsBindPose) {
  const Rig rig = makeArmRig();
  for (const glm::mat4& s : skinningMatrices(rig, restPose(rig)))
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        EXPECT_NEAR(s[c][r], c == r ? 1.0f : 0.0f, 1e-6f);
}

TEST(Pose, ClipPoseAtTheEndMatchesExplicitRotation) {
  const Rig rig = makeArmRig();
  const Pose a = clipPose(rig, rig.clips[0], rig.clips[0].duration);
  Pose b = restPose(rig);
  applyRotations(rig, parseJointRotations(rig, {"elbow=120,0,0"}), b);
  EXPECT_NEAR(std::abs(glm::dot(a.local[1].rotation, b.local[1].rotation)), 1.0f, 1e-6f);
}

TEST(Pose, RotationSpecErrorsNameTheProblem) {
  const Rig rig = makeArmRig();
  for (const char* bad : {"knee=1,2,3", "elbow=1,2", "elbow=1,2,x", "=1,2,3", "elbow",
                          "elbow=1,2,3,4", "elbow=nan,0,0"}) {
    try {
      parseJointRotations(rig, {bad});
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--rotate"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace isoskin
