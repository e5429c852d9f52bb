#include "isoskin/rig/pose_interpolation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

TEST(PoseInterpolation, BindPoseHasIdentitySkinning) {
  Rig rig = makeArmRig();
  // Rest transforms that differ from the bind pose: the bind pose must not follow them.
  rig.nodes[1].restLocal.rotation = glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 1, 0));
  for (const glm::mat4& s : skinningMatrices(rig, bindPose(rig)))
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        EXPECT_NEAR(s[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
}

TEST(PoseInterpolation, TurnAndSlerp) {
  const Rig rig = makeArmRig();
  const Pose a = restPose(rig);
  Pose b = a;
  b.local[1].rotation = glm::angleAxis(glm::radians(150.0f), glm::vec3(1, 0, 0));
  b.local[0].translation += glm::vec3(2, 0, 0);
  EXPECT_NEAR(largestTurnDegrees(a, b), 150.0, 1e-3);
  EXPECT_NEAR(largestTurnDegrees(b, a), 150.0, 1e-3);
  EXPECT_EQ(largestTurnDegrees(a, a), 0.0);
  const Pose m = interpolatePose(a, b, 0.4);
  EXPECT_NEAR(largestTurnDegrees(a, m), 60.0, 1e-3);  // constant angular speed
  EXPECT_NEAR(largestTurnDegrees(m, b), 90.0, 1e-3);
  EXPECT_NEAR(m.local[0].translation.x - a.local[0].translation.x, 0.8f, 1e-5f);
  EXPECT_EQ(interpolatePose(a, b, 0.0).local[1].rotation, a.local[1].rotation);
  EXPECT_EQ(interpolatePose(a, b, 1.0).local[1].rotation, b.local[1].rotation);
  // The shortest arc: q and -q are the same rotation, no turn.
  Pose c = a;
  c.local[1].rotation = -b.local[1].rotation;
  EXPECT_NEAR(largestTurnDegrees(b, c), 0.0, 1e-2);
}

}  // namespace
}  // namespace isoskin
