#include "isoskin/fields/bones.h"

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_import.h"
#include "test_models.h"

namespace isoskin {
namespace {

TEST(Bones, TheArmHasAnUpperAndALowerBone) {
  const Rig rig = makeArmRig();
  const std::vector<Bone> bones = computeBones(rig);
  ASSERT_EQ(bones.size(), 2u);  // the wrist carries no vertex and gets no bone
  EXPECT_EQ(bones[0].joint, 0);
  EXPECT_NEAR(glm::distance(bones[0].start, glm::vec3(0, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(bones[0].end, glm::vec3(0, 0, 5)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(bones[1].end, glm::vec3(0, 0, 10)), 0.0f, 1e-6f);
  EXPECT_EQ(bones[0].vertices + bones[1].vertices, rig.welding.weldedCount);
}

TEST(Bones, CullingKeepsExactlyTheVerticesTheFormulaSelects) {
  const Rig rig = makeArmRig();
  const std::vector<Bone> bones = computeBones(rig);
  const std::vector<int> dominant = dominantJoints(rig);
  const float h = 0.05f;
  size_t kept = 0;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    if (dominant[rig.welding.toWelded[v]] != 0) continue;
    const float t = boneParameter(bones[0], rig.restPositions[v]);
    // Bone 0 runs from z = 0 to z = 5 along +z: t = z / 5 exactly.
    EXPECT_NEAR(t, rig.restPositions[v].z / 5.0f, 1e-6f);
    kept += (h < t && t < 1 - h) ? 1 : 0;
  }
  // Rings at z = k/8 with 0.25 < z < 4.75 (k = 3..37): 35 rings of 32 vertices; the smoothstep
  // makes ring 40 (z = 5, weights 1/2 each) go to the lower joint index, the shoulder, but its
  // t = 1 is culled.
  EXPECT_EQ(kept, 35u * 32u);
}

TEST(Bones, LeafBonesEndWhereTheirVerticesEnd) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("cesium_man/cesium_man.gltf"), report);
  const std::vector<Bone> bones = computeBones(rig);
  EXPECT_GE(bones.size(), 15u);
  for (const Bone& b : bones) {
    EXPECT_GT(glm::distance(b.start, b.end), 1e-3f * rig.boundingDiagonal())
        << rig.joints[b.joint].name;
    EXPECT_LT(glm::distance(b.start, b.end), rig.boundingDiagonal()) << rig.joints[b.joint].name;
  }
}

}  // namespace
}  // namespace isoskin
