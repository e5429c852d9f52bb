#include "isoskin/rig/subdivide.h"

#include <iostream>
#include <map>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/skinning/skinning.h"
#include "test_models.h"

namespace isoskin {
namespace {

/// Triangles per welded edge: 2 for every edge of a closed mesh.
std::map<std::pair<uint32_t, uint32_t>, int> edgeUse(const Rig& rig) {
  std::map<std::pair<uint32_t, uint32_t>, int> use;
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  for (const glm::uvec3& t : mesh->triangles)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = t[c], b = t[(c + 1) % 3];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  return use;
}

bool closed(const Rig& rig) {
  for (const auto& [edge, n] : edgeUse(rig))
    if (n != 2) return false;
  return true;
}

TEST(Subdivide, ArmCountsAndClosedTopology) {
  const Rig arm = makeArmRig();
  const Rig sub = subdivideRig(arm);
  const size_t edges = edgeUse(arm).size();  // the arm has no seam duplicates
  ASSERT_EQ(arm.welding.weldedCount, arm.vertexCount());
  EXPECT_EQ(sub.vertexCount(), arm.vertexCount() + edges);  // 2594 + 7776
  EXPECT_EQ(sub.vertexCount(), 10370u);
  EXPECT_EQ(sub.triangles.size(), 4 * arm.triangles.size());
  EXPECT_EQ(sub.welding.weldedCount, sub.vertexCount());
  EXPECT_EQ(sub.weights.vertexCount(), sub.vertexCount());
  EXPECT_TRUE(closed(arm));
  EXPECT_TRUE(closed(sub));
  EXPECT_NO_THROW(validateRig(sub, "subdivided arm"));
  for (size_t v = 0; v < arm.vertexCount(); ++v)
    EXPECT_EQ(sub.restPositions[v], arm.restPositions[v]);
}

TEST(Subdivide, LbsOfAMidpointIsTheMidpointOfTheEndpoints) {
  const Rig arm = makeArmRig();
  const Rig sub = subdivideRig(arm);
  Pose pose = restPose(arm);
  applyRotations(arm, parseJointRotations(arm, {"elbow=73,10,-20", "shoulder=0,30,0"}), pose);
  std::vector<glm::vec3> lbs, lbsSub;
  skinLbs(arm, skinningMatrices(arm, pose), lbs);
  skinLbs(sub, skinningMatrices(sub, pose), lbsSub);
  for (size_t v = 0; v < arm.vertexCount(); ++v)
    EXPECT_LT(glm::length(lbsSub[v] - lbs[v]), 1e-5f);
  // Triangle 0's first edge: its midpoint is vertex 1 of the subdivided triangle 0. LBS is
  // linear in the position and in the weights; the midpoint of the endpoints' LBS equals the
  // midpoint's LBS exactly where the two endpoints have the same weights (one ring, one bone,
  // the usual case), and up to a term of the edge length times the weights' difference
  // elsewhere.
  int sameWeights = 0;
  for (size_t t = 0; t < arm.triangles.size(); ++t) {
    const uint32_t a = arm.triangles[t].x, b = arm.triangles[t].y;
    const uint32_t m = sub.triangles[4 * t].y;
    const glm::vec3 expected = 0.5f * (lbs[a] + lbs[b]);
    const float edge = glm::length(arm.restPositions[a] - arm.restPositions[b]);
    float dw = 0.0f;  // largest weight difference between the endpoints
    for (uint32_t j = 0; j < arm.joints.size(); ++j) {
      float wa = 0.0f, wb = 0.0f;
      for (uint32_t k = arm.weights.offsets[a]; k < arm.weights.offsets[a + 1]; ++k)
        if (arm.weights.joints[k] == j) wa = arm.weights.weights[k];
      for (uint32_t k = arm.weights.offsets[b]; k < arm.weights.offsets[b + 1]; ++k)
        if (arm.weights.joints[k] == j) wb = arm.weights.weights[k];
      dw = std::max(dw, std::abs(wa - wb));
    }
    EXPECT_EQ(sub.restPositions[m], 0.5f * (arm.restPositions[a] + arm.restPositions[b]));
    if (dw == 0.0f) {
      ++sameWeights;
      EXPECT_LT(glm::length(lbsSub[m] - expected), 1e-5f) << "triangle " << t;
    } else {
      EXPECT_LT(glm::length(lbsSub[m] - expected), 2.0f * dw * edge + 1e-5f) << "triangle " << t;
    }
  }
  EXPECT_GT(sameWeights, 1000);
}

TEST(Subdivide, MannequinySeamsWeldAgain) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("mannequiny/mannequiny.glb"), report);
  const Rig sub = subdivideRig(rig);
  EXPECT_EQ(sub.triangles.size(), 4 * rig.triangles.size());
  EXPECT_GT(sub.vertexCount(), 35000u);  // 37,364: 12,597 + 24,767 edges
  EXPECT_LT(sub.vertexCount(), 40000u);
  // Welded: the original welded vertices plus one per welded edge.
  EXPECT_EQ(sub.welding.weldedCount, rig.welding.weldedCount + edgeUse(rig).size());
  EXPECT_EQ(closed(sub), closed(rig));
  std::cout << "mannequiny: " << rig.vertexCount() << " vertices (" << rig.welding.weldedCount
            << " welded), subdivided: " << sub.vertexCount() << " (" << sub.welding.weldedCount
            << " welded)\n";
  ASSERT_EQ(sub.meshes.size(), rig.meshes.size());
  EXPECT_NO_THROW(validateRig(sub, "subdivided mannequiny"));
}

}  // namespace
}  // namespace isoskin
