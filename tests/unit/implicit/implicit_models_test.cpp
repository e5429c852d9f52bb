// The implicit deformer on the shared real models, measured the way `isoskin-cli compare`
// measures every method: finite output, a bounded distance from LBS, and ahead of LBS on volume
// and on new self-intersections averaged over the clip.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/rig_import.h"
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
  const ImplicitSkinningParams params;
  ImplicitDeformer implicit(rig, fitAndBakeFields(rig, params), params);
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

  // measureSequence has deformed the last frame: its output must be finite.
  std::vector<glm::vec3> out;
  implicit.deform(poseAt(frames.back()), out);
  for (const glm::vec3& p : out)
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));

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

}  // namespace
}  // namespace isoskin
