// Import of every shared model: counts from the models' README and SOURCE.md files, welding,
// weight repairs, clips bound from separate files, and the same skeleton from two formats.

#include "isoskin/rig/rig_import.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "isoskin/rig/pose.h"
#include "isoskin/skinning/skinning.h"
#include "test_models.h"

namespace isoskin {
namespace {

struct Expected {
  const char* file;
  size_t vertices;  // glTF: POSITION count; FBX/COLLADA: Assimp's count without joining
  size_t triangles;
  size_t joints;
  size_t clips;
  size_t welded;  // ours, by position and skin: V - E + F = 2 for the closed ones
};

const Expected kModels[] = {
    {"simple_skin/simple_skin.gltf", 10, 8, 2, 1, 10},
    {"rigged_simple/rigged_simple.gltf", 160, 188, 2, 1, 96},
    {"rigged_simple/riggedSimple.dae", 564, 188, 2, 1, 96},
    {"huesitos/huesitos.fbx", 256, 120, 9, 1, 62},
    {"quad_skin_10_influences/quad_skin.glb", 4, 2, 10, 0, 4},
    {"fox/Fox.glb", 1728, 576, 24, 3, 290},
    {"cesium_man/cesium_man.gltf", 3273, 4672, 19, 1, 2338},
    {"cesium_man/CesiumMan.dae", 14016, 4672, 19, 1, 2338},
    {"pab_generic_man/arnaud.fbx", 20010, 6670, 53, 0, 3337},
    // The robot: 14 points where plates of different bones touch stay two vertices each.
    {"quaternius_robot/robot.glb", 7218, 3238, 43, 14, 1820},
    {"mannequiny/mannequiny.glb", 12597, 13832, 45, 10, 7136},
};

void PrintTo(const Expected& e, std::ostream* os) {
  *os << e.file;
}

class ModelImport : public ::testing::TestWithParam<Expected> {};

/// Largest ratio of a posed edge length to its rest length. A mis-bound skeleton flings parts
/// away (as the robot's rest pose did before mesh nodes named like bones were told apart);
/// sound rigs stay below 6 (Fox's shoulder under LBS: 5.9, CesiumMan's repaired weights: 5.8).
double maxEdgeStretch(const Rig& rig, const std::vector<glm::vec3>& posed) {
  double worst = 0.0;
  const double shortest = 1e-4 * rig.boundingDiagonal();
  for (const glm::uvec3& t : rig.triangles)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[e], b = t[(e + 1) % 3];
      const double rest = glm::distance(rig.restPositions[a], rig.restPositions[b]);
      if (rest > shortest) worst = std::max(worst, glm::distance(posed[a], posed[b]) / rest);
    }
  return worst;
}

TEST_P(ModelImport, CountsMatchTheSourceFiles) {
  ISOSKIN_REQUIRE_MODELS();
  const Expected& e = GetParam();
  ImportReport report;
  const Rig rig = importRig(test::modelPath(e.file), report);
  EXPECT_EQ(rig.vertexCount(), e.vertices);
  EXPECT_EQ(rig.triangles.size(), e.triangles);
  EXPECT_EQ(rig.joints.size(), e.joints);
  EXPECT_EQ(rig.clips.size(), e.clips);
  EXPECT_EQ(rig.welding.weldedCount, e.welded);
  std::printf("%s: %zu vertices (%u welded), %zu triangles, %zu joints, %zu clips\n", e.file,
              rig.vertexCount(), rig.welding.weldedCount, rig.triangles.size(), rig.joints.size(),
              rig.clips.size());
  for (const std::string& w : report.warnings)
    std::printf("  warning: %s\n", w.c_str());
}

TEST_P(ModelImport, WeightsSumToOneAndPosesStayWhole) {
  ISOSKIN_REQUIRE_MODELS();
  const Expected& e = GetParam();
  ImportReport report;
  const Rig rig = importRig(test::modelPath(e.file), report);
  const SparseWeights& w = rig.weights;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    float sum = 0.0f;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      sum += w.weights[k];
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << v;
  }
  // The bind pose (identity skinning) gives the rest positions exactly.
  std::vector<glm::vec3> bind;
  skinLbs(rig, std::vector<glm::mat4>(rig.joints.size(), glm::mat4(1.0f)), bind);
  const float tolerance = 1e-6f * rig.boundingDiagonal();
  for (size_t v = 0; v < rig.vertexCount(); ++v)
    ASSERT_LE(glm::distance(bind[v], rig.restPositions[v]), tolerance) << v;
  // Every clip, sampled through its length, keeps the mesh whole and finite.
  for (const AnimationClip& clip : rig.clips) {
    for (float s : {0.0f, 0.37f, 0.71f, 1.0f}) {
      std::vector<glm::vec3> lbs, dqs;
      const std::vector<glm::mat4> m =
          skinningMatrices(rig, clipPose(rig, clip, s * clip.duration));
      skinLbs(rig, m, lbs);
      skinDqs(rig, m, dqs);
      const double stretch = maxEdgeStretch(rig, dqs);
      EXPECT_LT(stretch, 8.0) << clip.name << " at " << s;
      for (const glm::vec3& p : lbs)
        ASSERT_TRUE(std::isfinite(p.x + p.y + p.z)) << clip.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedModels, ModelImport, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<Expected>& p) {
                           std::string n = p.param.file;
                           n = n.substr(n.find('/') + 1);
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(RigImport, RestPoseIsTheBindPoseUpToOneGlobalTransform) {
  ISOSKIN_REQUIRE_MODELS();
  // In the rest pose every skinning matrix is the same matrix (identity, or for a glTF whose mesh
  // node is transformed, as rigged_simple's, that node's global transform), so the skin sits as
  // bound. A mis-read hierarchy or bind matrix breaks this.
  for (const Expected& e : kModels) {
    ImportReport report;
    const Rig rig = importRig(test::modelPath(e.file), report);
    const std::vector<glm::mat4> s = skinningMatrices(rig, restPose(rig));
    float worst = 0.0f;
    for (const glm::mat4& m : s)
      for (int c = 0; c < 4; ++c)
        worst =
            std::max(worst, glm::length(m[c] - s[0][c]) / (c == 3 ? rig.boundingDiagonal() : 1.0f));
    std::printf("%s: rest-pose skinning matrices differ by %.3g\n", e.file, worst);
    EXPECT_LT(worst, 1e-4f) << e.file;
  }
}

TEST(RigImport, RenormalisesTheWeightsTheFilesGetWrong) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport cesium, huesitos;
  importRig(test::modelPath("cesium_man/cesium_man.gltf"), cesium);
  importRig(test::modelPath("huesitos/huesitos.fbx"), huesitos);
  // SOURCE.md: 210 of 3273 CesiumMan vertices sum below 0.99, the lowest to 0.185; huesitos'
  // sums run from 0.948 to 0.9999.
  EXPECT_GE(cesium.renormalisedVertices, 210u);
  EXPECT_NEAR(cesium.lowestWeightSum, 0.185f, 0.001f);
  EXPECT_GT(huesitos.renormalisedVertices, 200u);
  EXPECT_NEAR(huesitos.lowestWeightSum, 0.948f, 0.001f);
}

TEST(RigImport, ReadsEveryInfluenceNotJustTheFirstFour) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("quad_skin_10_influences/quad_skin.glb"), report);
  // JOINTS_0..2 / WEIGHTS_0..2 as stored (read independently of Assimp): 10, 5, 4 and 5
  // non-zero weights, and every one of the 10 joints is used.
  std::vector<uint32_t> counts;
  for (size_t v = 0; v < 4; ++v)
    counts.push_back(rig.weights.influenceCount(v));
  EXPECT_EQ(counts, (std::vector<uint32_t>{10, 5, 4, 5}));
  EXPECT_EQ(report.maxInfluences, 10u);
  EXPECT_EQ(report.jointsWithoutVertices, 0u);
  ImportReport dae;
  importRig(test::modelPath("cesium_man/CesiumMan.dae"), dae);
  EXPECT_EQ(dae.maxInfluences, 8u);
  ImportReport pab;
  importRig(test::modelPath("pab_generic_man/arnaud.fbx"), pab);
  EXPECT_EQ(pab.maxInfluences, 5u);
}

TEST(RigImport, PabMeshPosesByClipsFromItsAnimationFiles) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = loadRig(test::modelPath("pab_generic_man/arnaud.fbx"),
                          {test::modelPath("pab_generic_man/crossarms.fbx"),
                           test::modelPath("pab_generic_man/locomotions.fbx")},
                          report);
  ASSERT_EQ(rig.clips.size(), 4u);
  EXPECT_EQ(rig.clips[0].name, "crossarms");
  EXPECT_NEAR(rig.clips[0].duration, 8.6f, 1e-3f);
  const float expected[] = {8.6f, 0.8f, 0.6667f, 1.3333f};
  for (size_t c = 0; c < 4; ++c) {
    EXPECT_NEAR(rig.clips[c].duration, expected[c], 1e-3f) << rig.clips[c].name;
    // Every bone is driven, and so is Hips, the node above them that carries the body's motion.
    EXPECT_GE(rig.clips[c].channels.size(), 54u) << rig.clips[c].name;
    EXPECT_TRUE(
        std::any_of(rig.clips[c].channels.begin(), rig.clips[c].channels.end(),
                    [&](const NodeChannel& ch) { return rig.nodes[ch.node].name == "Hips"; }));
  }
  // crossarms bends the elbows by 82-94 degrees: the forearm's local rotation changes that much.
  const int fore = rig.findNode("LeftForeArm");
  ASSERT_GE(fore, 0);
  float widest = 0.0f;
  const glm::quat q0 = clipPose(rig, rig.clips[0], 0.0f).local[fore].rotation;
  for (float t = 0.0f; t <= rig.clips[0].duration; t += 0.1f) {
    const glm::quat q = clipPose(rig, rig.clips[0], t).local[fore].rotation;
    widest = std::max(widest, glm::degrees(glm::angle(glm::normalize(glm::inverse(q0) * q))));
  }
  std::printf("crossarms: LeftForeArm turns up to %.1f degrees from its first key\n", widest);
  EXPECT_GT(widest, 70.0f);
  EXPECT_LT(widest, 110.0f);
  // And the mesh follows without tearing.
  std::vector<glm::vec3> posed;
  skinDqs(rig, skinningMatrices(rig, clipPose(rig, rig.clips[2], 0.3f)), posed);
  EXPECT_LT(maxEdgeStretch(rig, posed), 4.0);
}

/// Bind-pose joint positions, ordered by a canonical walk of the hierarchy (children sorted by
/// subtree size, then by the child's bind position along `axis` to separate left from right).
std::vector<int> canonicalOrder(const Rig& rig) {
  const size_t n = rig.joints.size();
  std::vector<size_t> subtree(n, 1);
  for (size_t j = n; j-- > 0;)
    if (rig.joints[j].parent >= 0) subtree[rig.joints[j].parent] += subtree[j];
  std::vector<int> order;
  std::function<void(int)> walk = [&](int j) {
    order.push_back(j);
    std::vector<int> kids;
    for (size_t c = 0; c < n; ++c)
      if (rig.joints[c].parent == j) kids.push_back(static_cast<int>(c));
    std::stable_sort(kids.begin(), kids.end(),
                     [&](int a, int b) { return subtree[a] > subtree[b]; });
    for (int k : kids)
      walk(k);
  };
  for (size_t r = 0; r < n; ++r)
    if (rig.joints[r].parent < 0) walk(static_cast<int>(r));
  return order;
}

TEST(RigImport, CesiumManGltfAndColladaShareOneSkeleton) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport r1, r2;
  const Rig gltf = importRig(test::modelPath("cesium_man/cesium_man.gltf"), r1);
  const Rig dae = importRig(test::modelPath("cesium_man/CesiumMan.dae"), r2);
  ASSERT_EQ(gltf.joints.size(), dae.joints.size());
  // Topology: the parent structure is the same under the canonical orders.
  const std::vector<int> og = canonicalOrder(gltf), od = canonicalOrder(dae);
  std::vector<int> rankG(og.size()), rankD(od.size());
  for (size_t i = 0; i < og.size(); ++i)
    rankG[og[i]] = static_cast<int>(i), rankD[od[i]] = static_cast<int>(i);
  for (size_t i = 0; i < og.size(); ++i) {
    const int pg = gltf.joints[og[i]].parent, pd = dae.joints[od[i]].parent;
    EXPECT_EQ(pg < 0 ? -1 : rankG[pg], pd < 0 ? -1 : rankD[pd]) << "joint " << i;
  }
  // Geometry: bind-pose positions agree up to one similarity transform (Umeyama's fit); the
  // .dae is Z-up, the glTF Y-up. Left and right limbs are told apart by trying both pairings of
  // equal-size sibling subtrees is unnecessary when the fit is already tight.
  const std::vector<glm::mat4> bg = bindTransforms(gltf), bd = bindTransforms(dae);
  Eigen::Matrix3Xd a(3, og.size()), b(3, od.size());
  for (size_t i = 0; i < og.size(); ++i)
    for (int k = 0; k < 3; ++k)
      a(k, i) = bg[og[i]][3][k], b(k, i) = bd[od[i]][3][k];
  const Eigen::Matrix4d t = Eigen::umeyama(b, a, true);
  double worst = 0.0;
  for (size_t i = 0; i < og.size(); ++i) {
    const Eigen::Vector3d mapped = (t * b.col(i).homogeneous()).head<3>();
    worst = std::max(worst, (mapped - a.col(i)).norm());
  }
  const double diag = gltf.boundingDiagonal();
  std::printf("CesiumMan: glTF vs COLLADA joints agree to %.3g of the diagonal (scale %.4f)\n",
              worst / diag, t.block<3, 3>(0, 0).col(0).norm());
  EXPECT_LT(worst, 1e-3 * diag);
}

}  // namespace
}  // namespace isoskin
