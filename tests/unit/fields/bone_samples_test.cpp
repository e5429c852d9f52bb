#include "isoskin/fields/bone_samples.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/weld.h"

namespace isoskin {
namespace {

SamplingParams allMode(double h) {
  SamplingParams p;
  p.mode = SamplingMode::All;
  p.h = h;
  return p;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& what) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(what) != std::string::npos; });
}

// The arm's vertices (shoulder z = 0, elbow z = 5, wrist z = 10) that a bone keeps by the seed's
// formula, computed here from the rest positions alone: t = (z - z0) / 5, kept when h < t on a
// culled start and t < 1 - h on a culled end. Ring k sits at z = k / 8; h = 0.07 puts no ring on
// a boundary (4.65 and 5.35).
std::vector<uint32_t> armKept(const Rig& rig, int joint, double h) {
  const std::vector<int> dominant = dominantJoints(rig);
  std::vector<uint32_t> kept;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    if (dominant[rig.welding.toWelded[v]] != joint) continue;
    const double z = rig.restPositions[v].z;
    const double t = joint == 0 ? z / 5.0 : (z - 5.0) / 5.0;
    const bool keep = joint == 0 ? t < 1.0 - h : h < t;  // the elbow is the only shared joint
    if (keep) kept.push_back(rig.welding.toWelded[v]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

TEST(BoneSamples, CullingKeepsExactlyTheVerticesTheFormulaSelects) {
  const Rig rig = makeArmRig();
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> s = selectSamples(rig, allMode(0.07), warnings);
  ASSERT_EQ(s.size(), 2u);
  for (int b = 0; b < 2; ++b) {
    std::vector<uint32_t> centres = s[b].centres;
    std::sort(centres.begin(), centres.end());
    EXPECT_EQ(centres, armKept(rig, b, 0.07)) << "bone " << b;
    EXPECT_EQ(s[b].centres.size() + s[b].culled.size(), s[b].vertices.size());
    EXPECT_FALSE(s[b].cullingSkipped);
  }
  // Upper arm: rings 0..37 (z <= 4.625) of 32 plus the shoulder-end centre; forearm: rings
  // 43..80 plus the wrist-end centre.
  EXPECT_EQ(s[0].centres.size(), 38u * 32u + 1u);
  EXPECT_EQ(s[1].centres.size(), 38u * 32u + 1u);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST(BoneSamples, EndCapsCloseOnlyTheCulledEnds) {
  const Rig rig = makeArmRig();
  std::vector<std::string> warnings;
  const double h = 0.07;
  SamplingParams atTheVertices = allMode(h);
  atTheVertices.capOffset = 0.0;
  const std::vector<BoneSamples> s = selectSamples(rig, atTheVertices, warnings);
  ASSERT_EQ(s.size(), 2u);
  // The upper arm is culled at the elbow only, the forearm at the elbow only (the wrist joint
  // carries no vertex, so no other field meets the forearm there).
  for (int b = 0; b < 2; ++b) {
    ASSERT_EQ(s[b].endCaps, 1u) << "bone " << b;
    const glm::dvec3 cap = s[b].points.back(), n = s[b].normals.back();
    EXPECT_NEAR(cap.x, 0.0, 1e-6);
    EXPECT_NEAR(cap.y, 0.0, 1e-6);
    const double t = b == 0 ? cap.z / 5.0 : (cap.z - 5.0) / 5.0;
    if (b == 0) {
      EXPECT_GE(t, 1.0 - h - 1e-9);
      EXPECT_LE(t, 1.0 + 1e-9);
      EXPECT_NEAR(n.z, 1.0, 1e-9);  // closes the upper arm towards the elbow: +axis
    } else {
      EXPECT_GE(t, -1e-9);
      EXPECT_LE(t, h + 1e-9);
      EXPECT_NEAR(n.z, -1.0, 1e-9);  // closes the forearm towards the elbow: -axis
    }
  }
  // By default the caps move out by the bone's thickness (farthest = radius 1), past the elbow.
  const std::vector<BoneSamples> out = selectSamples(rig, allMode(h), warnings);
  EXPECT_NEAR(out[0].points.back().z, s[0].points.back().z + 1.0, 1e-6);
  EXPECT_NEAR(out[1].points.back().z, s[1].points.back().z - 1.0, 1e-6);
  SamplingParams noCaps = allMode(h);
  noCaps.endCaps = false;
  for (const BoneSamples& b : selectSamples(rig, noCaps, warnings)) {
    EXPECT_EQ(b.endCaps, 0u);
    EXPECT_EQ(b.points.size(), b.centres.size());
  }
}

TEST(BoneSamples, NormalsPointAwayFromTheBone) {
  const Rig rig = makeArmRig();
  std::vector<std::string> warnings;
  for (const BoneSamples& b : selectSamples(rig, allMode(0.05), warnings))
    for (size_t k = 0; k < b.centres.size(); ++k) {
      const glm::dvec3 p = b.points[k];
      if (p.z < 0.2 || p.z > 9.8) continue;  // the cylinder's flat ends tilt their normals
      EXPECT_GT(glm::dot(b.normals[k], glm::dvec3(p.x, p.y, 0.0)), 0.9) << k;
      EXPECT_NEAR(glm::length(b.normals[k]), 1.0, 1e-6);
    }
  EXPECT_NEAR(selectSamples(rig, allMode(0.05), warnings)[0].farthest, 1.0, 1e-6);
}

TEST(BoneSamples, InwardWoundMeshesGetTheirNormalsFlippedWithAWarning) {
  Rig rig = makeArmRig();
  for (glm::uvec3& t : rig.triangles)
    std::swap(t.y, t.z);
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> s = selectSamples(rig, allMode(0.05), warnings);
  EXPECT_TRUE(mentions(warnings, "flipped"));
  const glm::dvec3 p = s[0].points[100];
  EXPECT_GT(glm::dot(s[0].normals[100], glm::dvec3(p.x, p.y, 0.0)), 0.9);
}

TEST(BoneSamples, PoissonModeThinsEachBoneToAboutTheTarget) {
  const Rig rig = makeArmRig();
  SamplingParams p;
  p.perBone = 40;
  p.h = 0.07;  // no ring on a culling boundary
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> s = selectSamples(rig, p, warnings);
  ASSERT_EQ(s.size(), 2u);
  for (const BoneSamples& b : s) {
    EXPECT_GE(b.centres.size(), 40u);
    EXPECT_LE(b.centres.size(), 46u);
    // Every centre is one of the kept vertices.
    std::vector<uint32_t> kept = armKept(rig, b.bone.joint, p.h);
    for (uint32_t id : b.centres)
      EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), id)) << id;
  }
  EXPECT_EQ(selectSamples(rig, p, warnings)[1].centres, s[1].centres);  // deterministic
}

// Gives the wrist joint `count` vertices of the arm's wrist end, weighted to it alone.
Rig armWithWristVertices(size_t count) {
  Rig rig = makeArmRig();
  const size_t n = rig.vertexCount();
  SparseWeights w;
  w.offsets.assign(1, 0);
  for (size_t v = 0; v < n; ++v) {
    if (v + count >= n) {  // the wrist-end centre and the last ring's last vertices
      w.joints.push_back(2);
      w.weights.push_back(1.0f);
    } else {
      for (uint32_t k = rig.weights.offsets[v]; k < rig.weights.offsets[v + 1]; ++k) {
        w.joints.push_back(rig.weights.joints[k]);
        w.weights.push_back(rig.weights.weights[k]);
      }
    }
    w.offsets.push_back(static_cast<uint32_t>(w.joints.size()));
  }
  rig.weights = w;
  return rig;
}

TEST(BoneSamples, ABoneWithTooFewVerticesGetsNoFieldAndSaysSo) {
  const Rig rig = armWithWristVertices(kMinBoneVertices - 1);
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> s = selectSamples(rig, allMode(0.07), warnings);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(mentions(warnings, "bone 'wrist'")) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_TRUE(mentions(warnings, "no field"));
  // No field meets the forearm at the wrist, so its end stays open to the wrist's vertices
  // rather than being culled and capped.
  EXPECT_EQ(s[1].endCaps, 1u);
  EXPECT_LT(s[1].normals.back().z, 0.0);

  // With enough vertices the wrist gets a field and the forearm is culled at both ends.
  warnings.clear();
  const std::vector<BoneSamples> s2 =
      selectSamples(armWithWristVertices(kMinBoneVertices + 8), allMode(0.07), warnings);
  ASSERT_EQ(s2.size(), 3u);
  EXPECT_EQ(s2[1].endCaps, 2u);
}

TEST(BoneSamples, CullingThatLeavesTooFewSamplesFallsBackToAllVertices) {
  const Rig rig = makeArmRig();
  std::vector<std::string> warnings;
  SamplingParams p = allMode(0.49);
  p.minSamples = 2000;  // more than either bone keeps
  const std::vector<BoneSamples> s = selectSamples(rig, p, warnings);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].cullingSkipped);
  EXPECT_TRUE(s[0].culled.empty());
  EXPECT_EQ(s[0].centres.size(), s[0].vertices.size());
  EXPECT_TRUE(mentions(warnings, "all are used instead"));
}

}  // namespace
}  // namespace isoskin
