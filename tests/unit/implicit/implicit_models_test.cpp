// The implicit deformer on the shared real models, measured the way `isoskin-cli compare`
// measures every method: finite output, a bounded distance from LBS, and ahead of LBS on volume
// and on new self-intersections averaged over the clip.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "arm_fixture.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/implicit/iso_tracker.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/pose_interpolation.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/skinning/skinning.h"
#include "rest_distance.h"
#include "test_models.h"

namespace isoskin {
namespace {

struct ModelClip {
  const char* name;
  const char* path;
  const char* clip;
};

class ImplicitOnModels : public ::testing::TestWithParam<ModelClip> {};

TEST_P(ImplicitOnModels, FiniteBoundedAndAheadOfLbs) {
  ISOSKIN_REQUIRE_MODELS();
  const ModelClip& c = GetParam();
  ImportReport report;
  const Rig rig = importRig(test::modelPath(c.path), report);
  const int clipIndex = rig.findClip(c.clip);
  ASSERT_GE(clipIndex, 0) << c.clip;
  const AnimationClip& clip = rig.clips[static_cast<size_t>(clipIndex)];
  const ImplicitSkinningParams params;  // the default: tracking
  const BakedFields fields = fitAndBakeFields(rig, params);
  ImplicitDeformer implicit(rig, fields, params);
  std::unique_ptr<Deformer> lbs = makeBaseDeformer(rig, "lbs");

  // Every second frame of the clip at 30 fps.
  std::vector<int> frames;
  for (int f = 0; f / 30.0 <= clip.duration + 1e-6; f += 2)
    frames.push_back(f);
  const PoseAtFrame poseAt = [&](int f) { return clipPose(rig, clip, float(f / 30.0)); };
  const QualityRest rest = makeQualityRest(rig);
  const QualitySummary mLbs =
      summariseQuality(measureSequence(rest, frames, poseAt, *lbs, nullptr));
  const std::vector<QualityMetrics> perFrame =
      measureSequence(rest, frames, poseAt, implicit, lbs.get());
  const QualitySummary mImp = summariseQuality(perFrame);

  // measureSequence has tracked the last frame (given back from the cache): it must be finite.
  std::vector<glm::vec3> out;
  implicit.deformFrame(frames.back(), poseAt, out);
  for (const glm::vec3& p : out)
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  // Do no harm (intersection_guard.h): in stateless mode nothing crosses that the base skinning
  // does not cross (under tracking the rule is against the carried start, not the base).
  ImplicitDeformer stateless(rig, fields, test::statelessParams());
  stateless.deform(poseAt(frames.back()), out);
  const std::vector<TrianglePair> corrected = newIntersectingPairs(rest, out);
  const std::vector<TrianglePair> base = newIntersectingPairs(rest, stateless.lastBase());
  EXPECT_TRUE(std::includes(base.begin(), base.end(), corrected.begin(), corrected.end()))
      << corrected.size() << " pairs cross after the correction, " << base.size() << " before";

  std::printf(
      "%s %s, %zu frames: volume lbs %.2f%% implicit %.2f%%; self-intersections lbs "
      "%.1f implicit %.1f; max distance from LBS %.2f%% of the diagonal\n",
      c.name, c.clip, frames.size(), 100.0 * *mLbs.meanVolumeRatio, 100.0 * *mImp.meanVolumeRatio,
      mLbs.meanSelfIntersections, mImp.meanSelfIntersections,
      100.0 * mImp.displacement->maxRelative);
  // No vertex leaves LBS by more than a tenth of the model (measured: at most 6%, the Fox).
  EXPECT_LT(mImp.displacement->maxRelative, 0.1);
  EXPECT_LT(std::abs(*mImp.meanVolumeRatio - 1.0), std::abs(*mLbs.meanVolumeRatio - 1.0));
  EXPECT_LT(mImp.meanSelfIntersections, mLbs.meanSelfIntersections);
}

INSTANTIATE_TEST_SUITE_P(
    Models, ImplicitOnModels,
    ::testing::Values(ModelClip{"cesium_man", "cesium_man/cesium_man.gltf", "animation_0"},
                      ModelClip{"fox", "fox/Fox.glb", "Run"},
                      ModelClip{"mannequiny", "mannequiny/mannequiny.glb", "run_root.001"}),
    [](const auto& p) { return std::string(p.param.name); });

// A welded component bound to one bone that nothing presses on moves rigidly with that bone:
// the robot's plates, over its punch, stay within 1e-5 of the diagonal of their bone's
// skinning transform of the rest pose.
TEST(ImplicitOnRigidParts, ComponentsBoundToOneBoneMoveRigidly) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("quaternius_robot/robot.glb"), report);
  const AnimationClip& clip = rig.clips[static_cast<size_t>(rig.findClip("Robot_Punch"))];
  const ImplicitSkinningParams params;
  ImplicitDeformer implicit(rig, fitAndBakeFields(rig, params), params);
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  // Per component: the joint carrying every one of its vertices with weight >= 0.999, or -1.
  std::vector<int> joint(mesh->componentClosed.size(), -2);
  std::vector<uint32_t> component(rig.vertexCount());
  for (size_t t = 0; t < rig.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      component[rig.triangles[t][k]] = mesh->triangleComponent[t];
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    int j = -1;
    for (uint32_t k = rig.weights.offsets[v]; k < rig.weights.offsets[v + 1]; ++k)
      if (rig.weights.weights[k] >= 0.999f) j = static_cast<int>(rig.weights.joints[k]);
    int& c = joint[component[v]];
    c = c == -2 ? j : (c == j ? c : -1);
  }
  const double tolerance = 1e-5 * rig.boundingDiagonal();
  size_t checked = 0, pressed = 0;
  for (int f = 0; f / 30.0 <= clip.duration + 1e-6; f += 3) {
    const Pose pose = clipPose(rig, clip, float(f / 30.0));
    const std::vector<glm::mat4> skinning = skinningMatrices(rig, pose);
    std::vector<glm::vec3> out;
    implicit.deform(pose, out);
    std::vector<bool> touched(joint.size(), false);  // a contact stop in the component
    for (size_t v = 0; v < rig.vertexCount(); ++v)
      if (implicit.lastCorrections()[v].stop == StopReason::Contact) touched[component[v]] = true;
    for (size_t k = 0; k < joint.size(); ++k) {
      if (joint[k] < 0) continue;
      if (touched[k]) {
        ++pressed;
        continue;
      }
      ++checked;
      double worst = 0.0;
      for (size_t v = 0; v < rig.vertexCount(); ++v) {
        if (component[v] != k) continue;
        const glm::vec3 rigid(skinning[static_cast<size_t>(joint[k])] *
                              glm::vec4(rig.restPositions[v], 1.0f));
        worst = std::max(worst, double(glm::length(out[v] - rigid)));
      }
      EXPECT_LT(worst, tolerance) << "component " << k << " frame " << f;
    }
  }
  std::printf("robot punch: %zu rigid component-frames checked, %zu pressed by another bone\n",
              checked, pressed);
  EXPECT_GT(checked, 100u);
}

// The confidence has no seams: across every welded edge of the male's body it changes by at
// most 1 / (confidence_rings + 1), so corrected and uncorrected skin meet smoothly; and it keeps
// a real share of the correction on average.
TEST(ImplicitOnModelsConfidence, SmoothAcrossEdges) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig =
      importRig(test::modelPath("quaternius_smooth_male/Smooth_Male_Casual.fbx"), report);
  const ImplicitSkinningParams params;
  const ImplicitDeformer implicit(rig, fitAndBakeFields(rig, params), params);
  const std::vector<float>& c = implicit.binding().confidence;
  float jump = 0.0f;
  for (const glm::uvec2& e : restMeshOf(rig)->edges)
    jump = std::max(jump, std::abs(c[e.x] - c[e.y]));
  double mean = 0.0;
  size_t none = 0;
  for (float x : c) {
    mean += x;
    none += x == 0.0f ? 1 : 0;
  }
  mean /= double(c.size());
  std::printf("male: largest confidence step across an edge %.3f; mean %.3f; %zu of %zu at 0\n",
              jump, mean, none, c.size());
  EXPECT_LE(jump, 1.0f / float(params.correction.confidenceRings + 1) + 1e-6f);
  EXPECT_GT(mean, 0.3);
}

// The horse's lips are modelled touching, and its Idle closes the jaw into them: DQS has new
// crossings there from the first frame. The fields do not explain the lips (confidence 0), so
// only the stages that move such skin part them: the crossing push, and after it the edge
// restoration, whose slides open them along the skin. Without both the implicit skin keeps every
// one of them.
TEST(ImplicitOnModelsCrossingPush, PartsTheLipsTheJawClosesIntoEachOther) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("mesh2motion_horse/horse-animations.glb"), report);
  const AnimationClip& clip = rig.clips[static_cast<size_t>(rig.findClip("Idle"))];
  const Pose pose = clipPose(rig, clip, 0.0f);
  ImplicitSkinningParams params;
  const BakedFields fields = fitAndBakeFields(rig, params);
  const QualityRest rest = makeQualityRest(rig);
  std::vector<glm::vec3> dqs, both, pushed, restored, neither;
  skinDqs(rig, skinningMatrices(rig, pose), dqs);
  ImplicitDeformer(rig, fields, params).deform(pose, both);
  params.correction.crossingPushRounds = 0;
  ImplicitDeformer(rig, fields, params).deform(pose, restored);
  params.correction.edgeRestorationIterations = 0;
  ImplicitDeformer(rig, fields, params).deform(pose, neither);
  params.correction.crossingPushRounds = ImplicitSkinningParams{}.correction.crossingPushRounds;
  ImplicitDeformer(rig, fields, params).deform(pose, pushed);
  const size_t inDqs = newIntersectingPairs(rest, dqs).size();
  const size_t left = newIntersectingPairs(rest, neither).size();
  std::printf(
      "horse Idle frame 0: new pairs DQS %zu, implicit without the push and the edge restoration "
      "%zu, with the push %zu, with the restoration %zu, with both %zu\n",
      inDqs, left, newIntersectingPairs(rest, pushed).size(),
      newIntersectingPairs(rest, restored).size(), newIntersectingPairs(rest, both).size());
  EXPECT_GE(inDqs, 10u);
  EXPECT_EQ(left, inDqs);
  EXPECT_EQ(newIntersectingPairs(rest, pushed).size(), 0u);
  EXPECT_EQ(newIntersectingPairs(rest, restored).size(), 0u);
  EXPECT_EQ(newIntersectingPairs(rest, both).size(), 0u);

  // Tracking shows the pushed skin, and carries the skin before the push to the next step.
  ImplicitSkinningParams tracked;
  tracked.correction.mode = CorrectionMode::Tracking;
  ImplicitDeformer deformer(rig, fields, tracked);
  IsoTracker tracker(rig, deformer);
  TrackingState state = tracker.bindState();
  tracker.track(state, pose);
  const size_t carried = newIntersectingPairs(rest, state.positions).size();
  std::printf("tracked: new pairs carried %zu, shown %zu\n", carried,
              newIntersectingPairs(rest, state.shown).size());
  EXPECT_EQ(newIntersectingPairs(rest, state.shown).size(), 0u);
  EXPECT_GE(carried, 10u);
}

// Return to rest (issue: history-dependent tracking): past a joint a bone's field often exceeds
// its neighbour's at rest, and tracking took that for contact at the bind pose (the Fox's skin
// moved by 0.9% of the diagonal, the horse's by 0.4%). Tracked to the bind pose, and tracked
// through a clip and back, every vertex is within 1e-4 of the diagonal of its rest position.
TEST(TrackingOnModels, TheBindPoseIsAFixedPointAndAClipReturnsToRest) {
  ISOSKIN_REQUIRE_MODELS();
  for (const ModelClip& c :
       {ModelClip{"fox", "fox/Fox.glb", "Run"},
        ModelClip{"horse", "mesh2motion_horse/horse-animations.glb", "lay_to_idle"}}) {
    ImportReport report;
    const Rig rig = importRig(test::modelPath(c.path), report);
    const AnimationClip& clip = rig.clips[static_cast<size_t>(rig.findClip(c.clip))];
    ImplicitSkinningParams params;
    params.correction.mode = CorrectionMode::Tracking;
    ImplicitDeformer deformer(rig, fitAndBakeFields(rig, params), params);
    IsoTracker tracker(rig, deformer);
    const double diagonal = rig.boundingDiagonal();
    TrackingState state = tracker.bindState();
    tracker.track(state, bindPose(rig));
    const double atBind = test::farthestFromRest(rig, state.shown) / diagonal;
    for (int f = 0; f / 30.0 <= clip.duration + 1e-6; ++f)
      tracker.track(state, clipPose(rig, clip, float(f / 30.0)));
    tracker.track(state, bindPose(rig));
    const double back = test::farthestFromRest(rig, state.shown) / diagonal;
    std::printf(
        "%s: at the bind pose, farthest vertex %.3g of the diagonal from rest; after %s "
        "and back, %.3g\n",
        c.name, atBind, c.clip, back);
    EXPECT_LT(atBind, 1e-4) << c.name;
    EXPECT_LT(back, 1e-4) << c.name;
  }
}

}  // namespace
}  // namespace isoskin
