#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "arm_fixture.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/quality/quality_metrics.h"

// The arm's fold (elbow 0 to 165 degrees) under tracking: what keeps its two limbs apart.
namespace isoskin {
namespace {

using test::arm;
using test::foldAt;
using test::foldPose;
using test::statelessParams;
using test::trackingParams;

// What tracking reaches on the fold: no pair up to 150 degrees (the target), where
// stateless has them from 135 on (core/implicit/README.md has the whole table; its target at 165
// degrees, 10 pairs at most, is not met, so it is not asserted).
TEST(IsoTracker, FoldKeepsFewerPairsThanStateless) {
  ImplicitDeformer stateless(arm().rig, arm().fields, statelessParams());
  ImplicitDeformer tracked(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> s, t;
  for (const int frame : {36, 48, 54, 56, 60}) {  // 90, 120, 135, 140 and 150 degrees
    stateless.deformFrame(frame, foldAt, s);
    tracked.deformFrame(frame, foldAt, t);
    const QualityMetrics ms = measureQuality(arm().rest, s, {});
    const QualityMetrics mt = measureQuality(arm().rest, t, {});
    std::printf(
        "fold %5.1f deg: stateless %4zu pairs, volume %.4f; tracking %4zu pairs, "
        "volume %.4f\n",
        2.5 * frame, ms.selfIntersections, *ms.volumeRatio, mt.selfIntersections, *mt.volumeRatio);
    EXPECT_EQ(mt.selfIntersections, 0u) << frame;
    EXPECT_NEAR(*mt.volumeRatio, 1.0, 0.02) << frame;
    if (frame >= 54) {
      EXPECT_GT(ms.selfIntersections, 0u) << frame;
    }
  }
}

// A lone pose (--rotate, a posing slider) is tracked from the bind pose in sub-steps of
// tracking.bind_step_degrees (2.5, the fold clip's frame step): the fold's poses alone have no
// pair, as along the clip (measured every 2.5 degrees from 130 to 155; asserted at 147.5 and
// 152.5). In steps of tracking.max_step_degrees (10), as before the bind step, they kept 27 and
// 28 (core/implicit/LIMITS.md, "A lone pose").
TEST(IsoTracker, ALonePoseIsTrackedInTheClipsSteps) {
  ImplicitSkinningParams coarse = trackingParams();
  coarse.tracking.bindStepDegrees = 10.0;
  ImplicitDeformer fine(arm().rig, arm().fields, trackingParams());
  ImplicitDeformer tenDegrees(arm().rig, arm().fields, coarse);
  std::vector<glm::vec3> f, t;
  size_t coarsePairs = 0;
  for (const int frame : {59, 61}) {  // 147.5 and 152.5 degrees
    fine.deform(foldAt(frame), f);
    tenDegrees.deform(foldAt(frame), t);
    const QualityMetrics mf = measureQuality(arm().rest, f, {});
    const size_t pt = measureQuality(arm().rest, t, {}).selfIntersections;
    std::printf("%5.1f deg alone: %zu pairs, volume %.4f (%zu in 10-degree steps)\n", 2.5 * frame,
                mf.selfIntersections, *mf.volumeRatio, pt);
    EXPECT_EQ(mf.selfIntersections, 0u) << frame;
    EXPECT_NEAR(*mf.volumeRatio, 1.0, 0.02) << frame;
    coarsePairs += pt;
  }
  EXPECT_GT(coarsePairs, 0u);
}

// Two things keep the fold apart to 150 degrees in 2.5-degree steps, and each does alone: the
// crease carry (tracking.crease_carry), and the split steps (tracking.max_splits, the default 2),
// where a step whose carry makes two sheets of skin pressed into each other cross (and neither
// the state before nor the base skinning does) goes as half steps. With neither, the fold
// crosses from 142.5 degrees on (17, 39 and 93 pairs at 142.5, 145 and 150).
TEST(IsoTracker, SplitStepsOrTheCreaseCarryKeepTheFoldApartTo150Degrees) {
  ImplicitSkinningParams splitOnly = trackingParams(), creaseOnly = trackingParams();
  splitOnly.tracking.creaseCarry = false;
  creaseOnly.tracking.maxSplits = 0;
  ImplicitSkinningParams neither = creaseOnly;
  neither.tracking.creaseCarry = false;
  ImplicitDeformer both(arm().rig, arm().fields, trackingParams());
  ImplicitDeformer split(arm().rig, arm().fields, splitOnly);
  ImplicitDeformer crease(arm().rig, arm().fields, creaseOnly);
  ImplicitDeformer none(arm().rig, arm().fields, neither);
  std::vector<glm::vec3> out;
  size_t nonePairs = 0;
  for (int frame = 0; frame <= 60; ++frame) {  // to 150 degrees
    size_t pairs[4];
    double volume[4];
    ImplicitDeformer* deformers[4] = {&both, &split, &crease, &none};
    for (int k = 0; k < 4; ++k) {
      deformers[k]->deformFrame(frame, foldAt, out);
      if (frame < 56) continue;
      const QualityMetrics m = measureQuality(arm().rest, out, {});
      pairs[k] = m.selfIntersections;
      volume[k] = *m.volumeRatio;
    }
    if (frame < 56) continue;
    std::printf(
        "fold %5.1f deg: %3zu pairs, volume %.4f (split steps only %zu, crease carry only %zu, "
        "neither %zu)\n",
        2.5 * frame, pairs[0], volume[0], pairs[1], pairs[2], pairs[3]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(pairs[k], 0u) << frame << " " << k;
      EXPECT_NEAR(volume[k], 1.0, 0.02) << frame << " " << k;
    }
    nonePairs += pairs[3];
  }
  EXPECT_GT(nonePairs, 0u);
  // And in 1.25-degree steps.
  ImplicitDeformer finer(arm().rig, arm().fields, trackingParams());
  const PoseAtFrame fine = [](int frame) { return foldPose(frame, 2.0 * test::kFoldFps); };
  for (int frame = 112; frame <= 120; frame += 2) {
    finer.deformFrame(frame, fine, out);
    const size_t pairs = measureQuality(arm().rest, out, {}).selfIntersections;
    std::printf("fold %6.2f deg in 1.25 degree steps: %3zu pairs\n", 1.25 * frame, pairs);
    EXPECT_EQ(pairs, 0u) << frame;
  }
}

// Skin held at a crease is carried across it as the crease moves, by half the joint's turn where
// it closes (tracking.crease_carry). Carried by its home bone alone, the forearm's side went
// across the crease by the whole turn at every step, and past 152.5 degrees the correction no
// longer parted what the start crossed (33 and 41 pairs at 155 and 157.5 degrees, 249 at 165;
// with the crease carry 0, 0 and 139).
TEST(IsoTracker, TheCreaseCarryKeepsTheFoldApartTo157Degrees) {
  ImplicitSkinningParams homeOnly = trackingParams();
  homeOnly.tracking.creaseCarry = false;
  ImplicitDeformer crease(arm().rig, arm().fields, trackingParams());
  ImplicitDeformer home(arm().rig, arm().fields, homeOnly);
  std::vector<glm::vec3> c, h;
  for (int frame = 0; frame <= 66; ++frame) {
    crease.deformFrame(frame, foldAt, c);
    home.deformFrame(frame, foldAt, h);
    if (frame < 62 || frame == 64 || frame == 65) continue;  // 155, 157.5 and 165 degrees
    const QualityMetrics mc = measureQuality(arm().rest, c, {});
    const size_t ph = measureQuality(arm().rest, h, {}).selfIntersections;
    std::printf("fold %5.1f deg: %3zu pairs, volume %.4f (%3zu carried by the home bone)\n",
                2.5 * frame, mc.selfIntersections, *mc.volumeRatio, ph);
    EXPECT_NEAR(*mc.volumeRatio, 1.0, 0.02) << frame;
    if (frame < 66) {
      EXPECT_EQ(mc.selfIntersections, 0u) << frame;
      EXPECT_GT(ph, 0u) << frame;
    } else {
      EXPECT_LT(mc.selfIntersections, ph);
    }
  }
}

// At the sides of a deep fold the two limbs' gradients differ by 30 degrees or less, under the
// penetration angle: without the side rule both skins converged onto the one blended envelope
// and crossed there (the upper arm's side at 165 degrees sat at f_upper 0.40, f_forearm 0.42).
TEST(IsoTracker, TheSidesOfADeepFoldStayApart) {
  ImplicitSkinningParams off = trackingParams();
  off.tracking.sideLead = 1.0;
  ImplicitDeformer sides(arm().rig, arm().fields, trackingParams());
  ImplicitDeformer blended(arm().rig, arm().fields, off);
  std::vector<glm::vec3> s, b;
  for (const int frame : {63, 66}) {  // 157.5 and 165 degrees
    sides.deformFrame(frame, foldAt, s);
    blended.deformFrame(frame, foldAt, b);
    const size_t ps = measureQuality(arm().rest, s, {}).selfIntersections;
    const size_t pb = measureQuality(arm().rest, b, {}).selfIntersections;
    std::printf("fold %5.1f deg: %4zu pairs with the side rule, %4zu without\n", 2.5 * frame, ps,
                pb);
    EXPECT_LT(ps, pb) << frame;
  }
}

// Skin pressed into a crease is carried with its home bone, not by its blend of influences:
// carried by the blend, rows of the upper arm's skin with different weights slid along the
// contact surface by different amounts every step and folded over each other on it, so the
// finer the steps the earlier the fold crossed itself (1.25 degree steps: 1 to 34 pairs in 27
// of the 41 frames from 90 to 140 degrees, at 92.5 and 108.75 degrees every one between
// triangles of one limb with all six corners held at the contact).
TEST(IsoTracker, SkinInContactKeepsItsOrderAtFineSteps) {
  const Rig& rig = arm().rig;
  const PoseAtFrame fine = [](int frame) { return foldPose(frame, 2.0 * test::kFoldFps); };
  // Without split steps, which part the blended carry's crossings too: the carry alone.
  ImplicitSkinningParams carry = trackingParams();
  carry.tracking.maxSplits = 0;
  ImplicitSkinningParams blend = carry;
  blend.tracking.rigidContacts = false;
  ImplicitDeformer rigid(rig, arm().fields, carry);
  ImplicitDeformer blended(rig, arm().fields, blend);
  std::vector<glm::vec3> r, b;
  size_t blendedPairs = 0;
  for (int frame = 0; frame <= 112; ++frame) {  // to 140 degrees
    rigid.deformFrame(frame, fine, r);
    blended.deformFrame(frame, fine, b);
    if (frame % 8 != 0 || frame < 64) continue;
    const QualityMetrics mr = measureQuality(arm().rest, r, {});
    const size_t pb = measureQuality(arm().rest, b, {}).selfIntersections;
    std::printf(
        "fold %6.2f deg in 1.25 degree steps: %3zu pairs, volume %.4f (%3zu carried by "
        "the blend)\n",
        1.25 * frame, mr.selfIntersections, *mr.volumeRatio, pb);
    EXPECT_EQ(mr.selfIntersections, 0u) << frame;
    EXPECT_NEAR(*mr.volumeRatio, 1.0, 0.02) << frame;
    blendedPairs += pb;
  }
  EXPECT_GT(blendedPairs, 0u);
}

// A held pose keeps its skin: the fold reaches 165 degrees at frame 66 and holds after it. Each
// frame of the hold corrected again from the last, vertices moved by up to 4% of the diagonal
// every frame (skin a stage after the march had put across a contact surface went back onto it).
// The hold gives back the skin and the records of the frame that reached the pose, whichever
// way it is reached: along the clip, alone, or resumed from a cached frame of the hold.
TEST(IsoTracker, AHeldFoldKeepsItsSkinAndRecords) {
  const auto displacements = [](const ImplicitDeformer& d) {
    std::vector<glm::vec3> out;
    for (const Correction& c : d.lastCorrections())
      out.push_back(c.displacement);
    return out;
  };
  ImplicitDeformer along(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> reached, held;
  along.deformFrame(66, foldAt, reached);
  const std::vector<glm::vec3> records = displacements(along);
  for (int frame = 67; frame <= 70; ++frame) {
    along.deformFrame(frame, foldAt, held);
    EXPECT_EQ(held, reached) << frame;
    EXPECT_EQ(displacements(along), records) << frame;
  }
  ImplicitDeformer alone(arm().rig, arm().fields, trackingParams());
  alone.deformFrame(69, foldAt, held);  // frame 66 is not a checkpoint: it is shown for the hold
  EXPECT_EQ(held, reached);
  EXPECT_EQ(displacements(alone), records);
  alone.deformFrame(72, foldAt, held);  // from frame 69's cached state and records
  EXPECT_EQ(held, reached);
  EXPECT_EQ(displacements(alone), records);
}

}  // namespace
}  // namespace isoskin
