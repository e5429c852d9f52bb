#include "isoskin/skinning/delta_mush.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/weld.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
namespace {

constexpr float kArmLength = 10.0f;

Pose bentPose(const Rig& rig, float elbowDegrees, float shoulderDegrees = 0.0f) {
  Pose pose = restPose(rig);
  applyRotations(rig,
                 {{0, glm::angleAxis(glm::radians(shoulderDegrees), glm::vec3(0, 1, 0))},
                  {1, glm::angleAxis(glm::radians(elbowDegrees), glm::vec3(1, 0, 0))}},
                 pose);
  return pose;
}

/// The arm with the seam of a UV map: the vertices of segment 0 are duplicated and the
/// triangles of the last column (segment 31 to 0) use the duplicates. Same welded topology.
Rig armWithSeam() {
  Rig rig = makeArmRig();
  const uint32_t segs = 32, rings = 81, original = static_cast<uint32_t>(rig.vertexCount());
  std::vector<uint32_t> duplicateOf(original, UINT32_MAX);
  SparseWeights w;
  w.offsets = rig.weights.offsets;
  w.joints = rig.weights.joints;
  w.weights = rig.weights.weights;
  for (uint32_t k = 0; k < rings; ++k) {
    const uint32_t v = k * segs;
    duplicateOf[v] = static_cast<uint32_t>(rig.restPositions.size());
    rig.restPositions.push_back(rig.restPositions[v]);
    for (uint32_t i = rig.weights.offsets[v]; i < rig.weights.offsets[v + 1]; ++i) {
      w.joints.push_back(rig.weights.joints[i]);
      w.weights.push_back(rig.weights.weights[i]);
    }
    w.offsets.push_back(static_cast<uint32_t>(w.joints.size()));
  }
  rig.weights = w;
  for (uint32_t k = 0; k + 1 < rings; ++k) {
    // The two triangles of quad (k, segment 31): a = k*32+31, b = k*32+0, c = b+32, d = a+32.
    for (uint32_t t = 2 * (k * segs + 31); t < 2 * (k * segs + 31) + 2; ++t)
      for (int c = 0; c < 3; ++c) {
        uint32_t& id = rig.triangles[t][c];
        if (id % segs == 0 && id < original - 2) id = duplicateOf[id];
      }
  }
  rig.meshes.front().vertexCount = static_cast<uint32_t>(rig.vertexCount());
  rig.welding = weldByPosition(rig.restPositions, 1e-6f * rig.boundingDiagonal());
  validateRig(rig, "seam arm");
  return rig;
}

TEST(DeltaMush, NeighboursAreTheOneRings) {
  // Two triangles sharing an edge, and a collapsed one, over six distinct positions.
  Rig rig;
  for (int i = 0; i < 6; ++i)
    rig.restPositions.emplace_back(i, i * i, 0);
  rig.triangles = {{0, 1, 2}, {2, 1, 3}, {3, 3, 4}};
  rig.welding = weldByPosition(rig.restPositions, 0.0f);
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  const VertexRows& n = mesh->neighbours;
  ASSERT_EQ(n.vertexCount(), 6u);
  auto ring = [&](uint32_t v) {
    return std::vector<uint32_t>(n.ids.begin() + n.offsets[v], n.ids.begin() + n.offsets[v + 1]);
  };
  EXPECT_EQ(ring(0), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(ring(1), (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(ring(3), (std::vector<uint32_t>{1, 2, 4}));
  EXPECT_EQ(ring(4), (std::vector<uint32_t>{3}));
  EXPECT_TRUE(ring(5).empty());
}

TEST(DeltaMush, PlainSmoothingShrinksTheArm) {
  // The reason for the deltas: uniform Laplacian smoothing alone pulls the cylinder in.
  const Rig arm = makeArmRig();
  std::vector<glm::dvec3> p(arm.restPositions.begin(), arm.restPositions.end());
  smoothUniform(restMeshOf(arm)->neighbours, 10, 0.5f, p);
  const double r = std::hypot(p[40 * 32].x, p[40 * 32].y);
  std::printf("elbow ring radius after 10 smoothing steps: %.6f\n", r);
  EXPECT_LT(r, 0.999);
  EXPECT_GT(r, 0.9);
  // The ends (fans around a centre) pull in along z much more.
  EXPECT_GT(p[0].z, 0.01);
}

TEST(DeltaMush, RestPoseIsAFixedPoint) {
  const Rig arm = makeArmRig();
  DeltaMushDeformer mush(arm);
  EXPECT_EQ(mush.name(), "deltamush");
  std::vector<glm::vec3> out;
  mush.deform(restPose(arm), out);
  ASSERT_EQ(out.size(), arm.vertexCount());
  float worst = 0.0f;
  for (size_t v = 0; v < out.size(); ++v)
    worst = std::max(worst, glm::distance(out[v], arm.restPositions[v]));
  std::printf("delta mush at rest: max distance from rest %.3g\n", worst);
  EXPECT_LT(worst, 1e-5f * kArmLength);
}

TEST(DeltaMush, RigidPartsFollowLbs) {
  // Far from the blend zone (z in [4, 6]) everything moves rigidly with one bone, and the
  // smoothing (10 steps reach 10 rings, 1.25 units) never sees the elbow: Delta Mush = LBS.
  const Rig arm = makeArmRig();
  const Pose pose = bentPose(arm, 90.0f, 30.0f);
  std::vector<glm::vec3> mush, lbs;
  DeltaMushDeformer(arm).deform(pose, mush);
  skinLbs(arm, skinningMatrices(arm, pose), lbs);
  size_t checked = 0;
  for (size_t v = 0; v < arm.vertexCount(); ++v) {
    const float z = arm.restPositions[v].z;
    if (z > 2.5f && z < 7.5f) continue;
    EXPECT_LT(glm::distance(mush[v], lbs[v]), 1e-5f * kArmLength) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

TEST(DeltaMush, SeamDuplicatesMoveIdentically) {
  const Rig plain = makeArmRig();
  const Rig seam = armWithSeam();
  ASSERT_EQ(seam.vertexCount(), plain.vertexCount() + 81);
  ASSERT_EQ(seam.welding.weldedCount, plain.vertexCount());
  const Pose pose = bentPose(plain, 120.0f);
  std::vector<glm::vec3> a, b;
  DeltaMushDeformer(plain).deform(pose, a);
  DeltaMushDeformer(seam).deform(pose, b);
  for (size_t v = 0; v < seam.vertexCount(); ++v) {
    const uint32_t w = seam.welding.toWelded[v];
    EXPECT_EQ(b[v], a[w]) << "vertex " << v;  // the same welded vertex, bit for bit
  }
}

TEST(DeltaMush, FactoryAndParameters) {
  const Rig arm = makeArmRig();
  EXPECT_EQ(makeBaseDeformer(arm, "deltamush")->name(), "deltamush");
  EXPECT_THROW(makeBaseDeformer(arm, "mush"), InputError);
  EXPECT_THROW(DeltaMushDeformer(arm, DeltaMushParams{-1, 0.5f}), InputError);
  EXPECT_THROW(DeltaMushDeformer(arm, DeltaMushParams{10, 0.0f}), InputError);
  EXPECT_THROW(DeltaMushDeformer(arm, DeltaMushParams{10, 1.5f}), InputError);
  // No smoothing: the deltas are zero and Delta Mush is LBS.
  const Pose pose = bentPose(arm, 60.0f);
  std::vector<glm::vec3> mush, lbs;
  DeltaMushDeformer(arm, DeltaMushParams{0, 0.5f}).deform(pose, mush);
  skinLbs(arm, skinningMatrices(arm, pose), lbs);
  for (size_t v = 0; v < arm.vertexCount(); ++v)
    EXPECT_LT(glm::distance(mush[v], lbs[v]), 1e-6f * kArmLength);
}

TEST(DeltaMush, ArmBentFigures) {
  const Rig arm = makeArmRig();
  const QualityRest rest = makeQualityRest(arm);
  for (float degrees : {90.0f, 120.0f}) {
    const Pose pose = bentPose(arm, degrees);
    std::vector<glm::vec3> mush, lbs;
    DeltaMushDeformer(arm).deform(pose, mush);
    skinLbs(arm, skinningMatrices(arm, pose), lbs);
    const QualityMetrics m = measureQuality(rest, mush, lbs);
    const QualityMetrics l = measureQuality(rest, lbs);
    std::printf(
        "%3.0f deg: deltamush volume %.3f%% (LBS %.3f%%), pairs %zu (LBS %zu), edge "
        "distortion mean %.4f max %.4f (LBS %.4f %.4f), max from LBS %.4f\n",
        degrees, 100 * *m.volumeRatio, 100 * *l.volumeRatio, m.selfIntersections,
        l.selfIntersections, m.meanEdgeDistortion, m.maxEdgeDistortion, l.meanEdgeDistortion,
        l.maxEdgeDistortion, m.displacement->max);
  }
}

}  // namespace
}  // namespace isoskin
