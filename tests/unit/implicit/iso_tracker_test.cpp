#include "isoskin/implicit/iso_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "arm_fixture.h"
#include "isoskin/base/error.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose_interpolation.h"
#include "isoskin/skinning/skinning.h"
#include "rest_distance.h"

namespace isoskin {
namespace {

using test::arm;
using test::foldAt;
using test::statelessParams;
using test::trackingParams;

bool sameBytes(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

TEST(IsoTracker, BindStateIsTheRestShapeAndAFixedPoint) {
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> out;
  d.deform(bindPose(arm().rig), out);
  const double tol = 1e-5 * arm().rig.boundingDiagonal();
  for (size_t v = 0; v < out.size(); ++v)
    ASSERT_LT(glm::distance(out[v], arm().rig.restPositions[v]), tol) << v;
}

TEST(IsoTracker, AFrameIsTheSameAloneAsInItsSequence) {
  std::vector<std::vector<glm::vec3>> sequence(25);
  {
    ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
    for (int f = 0; f < 25; ++f)
      d.deformFrame(f, foldAt, sequence[static_cast<size_t>(f)]);
    // A jump back resumes from the cache and gives the same bytes.
    std::vector<glm::vec3> again;
    d.deformFrame(18, foldAt, again);
    EXPECT_TRUE(sameBytes(again, sequence[18]));
  }
  for (const int threads : {1, 2}) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
    std::vector<glm::vec3> out;
    for (const int f : {24, 20, 21})  // a range not starting at 0, and scrubbing backwards
    {
      d.deformFrame(f, foldAt, out);
      EXPECT_TRUE(sameBytes(out, sequence[static_cast<size_t>(f)]))
          << "frame " << f << " at " << threads << " threads";
    }
  }
  // The history matters: frame 24 tracked along the clip is not the stateless frame 24.
  ImplicitDeformer stateless(arm().rig, arm().fields, statelessParams());
  std::vector<glm::vec3> s;
  stateless.deformFrame(24, foldAt, s);
  EXPECT_FALSE(sameBytes(s, sequence[24]));
}

TEST(IsoTracker, ASequenceIsTheSameFrameByFrameAndHashesEachPoseOnce) {
  const std::vector<int> frames = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  std::vector<std::vector<glm::vec3>> single;
  {
    ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
    for (const int f : frames) {
      single.emplace_back();
      d.deformFrame(f, foldAt, single.back());
    }
  }
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  size_t evaluated = 0;
  const PoseAtFrame counted = [&](int f) {
    ++evaluated;
    return foldAt(f);
  };
  size_t visited = 0;
  d.deformFrames(
      frames, counted,
      [&](size_t i, const std::vector<glm::vec3>& positions) {
        ASSERT_EQ(i, visited++);
        EXPECT_TRUE(sameBytes(positions, single[i])) << "frame " << frames[i];
      },
      noProgress());
  EXPECT_EQ(visited, frames.size());
  // Frames 0 .. 20 hashed once and tracked once; frame by frame, the hashing alone evaluates
  // 7 + 8 + .. + 21 = 210 poses.
  EXPECT_EQ(evaluated, 42u);
  // A stop asked for by the visitor keeps the states cached on the way: frame 12 again tracks
  // nothing.
  ImplicitDeformer stopped(arm().rig, arm().fields, trackingParams());
  EXPECT_THROW(stopped.deformFrames(
                   frames, foldAt,
                   [&](size_t i, const std::vector<glm::vec3>&) {
                     if (frames[i] == 12) throw Cancelled();
                   },
                   noProgress()),
               Cancelled);
  const size_t made = stopped.correctionCount();
  std::vector<glm::vec3> again;
  stopped.deformFrame(12, foldAt, again);
  EXPECT_EQ(stopped.correctionCount(), made);
  EXPECT_TRUE(sameBytes(again, single[6]));
}

TEST(IsoTracker, ACachedFrameAskedAgainComesBackWithItsRecords) {
  // Frame 0 (a checkpoint) after the clip's later frames, as a looped playback asks for it:
  // the bytes and the records of frame 0 tracked first, and no correction made.
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> first, later, again;
  d.deformFrame(0, foldAt, first);
  const std::vector<Correction> records = d.lastCorrections();
  const std::vector<glm::vec3> base = d.lastBase();
  const std::vector<int16_t> contacts = d.lastContacts();
  for (int f = 1; f <= 20; ++f)
    d.deformFrame(f, foldAt, later);
  ASSERT_FALSE(sameBytes(d.lastBase(), base));
  const size_t made = d.correctionCount();
  // The last frame asked (20, no checkpoint) is kept too.
  d.deformFrame(20, foldAt, again);
  EXPECT_EQ(d.correctionCount(), made);
  EXPECT_TRUE(sameBytes(again, later));
  d.deformFrame(0, foldAt, again);
  EXPECT_EQ(d.correctionCount(), made);
  EXPECT_TRUE(sameBytes(again, first));
  EXPECT_TRUE(sameBytes(d.lastBase(), base));
  EXPECT_EQ(d.lastContacts(), contacts);
  ASSERT_EQ(d.lastCorrections().size(), records.size());
  for (size_t v = 0; v < records.size(); ++v) {
    const Correction& a = d.lastCorrections()[v];
    const Correction& b = records[v];
    ASSERT_TRUE(a.displacement == b.displacement && a.iterations == b.iterations &&
                a.stop == b.stop && a.residual == b.residual && a.confidence == b.confidence &&
                a.contactBone == b.contactBone && a.guarded == b.guarded &&
                a.unfolded == b.unfolded && a.repaired == b.repaired && a.pushed == b.pushed &&
                a.despiked == b.despiked)
        << v;
  }
  // Frame 19 is tracked, from frame 16's checkpoint.
  d.deformFrame(19, foldAt, again);
  EXPECT_GT(d.correctionCount(), made);
}

TEST(IsoTracker, AChangedSequenceMissesTheCache) {
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> folded, held;
  d.deformFrame(30, foldAt, folded);
  // The same pose at frame 30, reached by holding it from frame 0: another path.
  const PoseAtFrame hold = [](int) { return foldAt(30); };
  d.deformFrame(30, hold, held);
  ImplicitDeformer fresh(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> heldFresh;
  fresh.deformFrame(30, hold, heldFresh);
  EXPECT_TRUE(sameBytes(held, heldFresh));
}

TEST(IsoTracker, TheRecordsAreOfTheCorrectionOfTheBaseSkinning) {
  // What diagnose, the GUI's chart and the correction layer show: the tracked frame against
  // DQS of the same pose, not against the start the path carried there.
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> out, dqs;
  d.deformFrame(60, foldAt, out);
  skinDqs(arm().rig, skinningMatrices(arm().rig, foldAt(60)), dqs);
  ASSERT_EQ(d.lastBase().size(), dqs.size());
  ASSERT_EQ(d.lastCorrections().size(), out.size());
  double largest = 0.0;
  for (size_t v = 0; v < out.size(); ++v) {
    ASSERT_LT(glm::distance(d.lastBase()[v], dqs[v]), 1e-5f) << v;
    const Correction& r = d.lastCorrections()[v];
    ASSERT_LT(glm::distance(r.displacement, out[v] - dqs[v]), 1e-5f) << v;
    largest = std::max(largest, static_cast<double>(r.magnitude));
  }
  EXPECT_GT(largest, 0.05);  // the fold at 150 degrees is corrected
}

// Asks for a stop at its `stopAt`-th poll; records the percentages it is given.
class StopAfter : public Progress {
 public:
  explicit StopAfter(int stopAt) : stopAt_(stopAt) {}
  bool wasInterrupted(int percent) override {
    if (percent >= 0) percents.push_back(percent);
    return ++polls_ >= stopAt_;
  }
  std::vector<int> percents;

 private:
  int stopAt_, polls_ = 0;
};

TEST(IsoTracker, ACancelledTrackKeepsItsCheckpointsAndResumesToTheSameBytes) {
  std::vector<glm::vec3> whole;
  ImplicitDeformer reference(arm().rig, arm().fields, trackingParams());
  reference.deformFrame(40, foldAt, whole);

  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  std::vector<glm::vec3> out;
  StopAfter stop(30);  // about frame 29, past frame 16's checkpoint (a poll a sub-step)
  EXPECT_THROW(d.deformFrame(40, foldAt, out, stop), Cancelled);
  ASSERT_FALSE(stop.percents.empty());
  EXPECT_TRUE(std::is_sorted(stop.percents.begin(), stop.percents.end()));
  EXPECT_LT(stop.percents.back(), 100);

  StopAfter never(1 << 30);
  d.deformFrame(40, foldAt, out, never);
  EXPECT_TRUE(sameBytes(out, whole));
  // It resumed from a checkpoint: fewer frames to go than 41 (one sub-step each).
  ASSERT_FALSE(never.percents.empty());
  EXPECT_EQ(never.percents.front(), 0);
  EXPECT_LT(never.percents.size(), 41u);
}

TEST(IsoTracker, ALonePoseReportsItsSubSteps) {
  // A posing slider's pose goes from the bind pose in steps of tracking.bind_step_degrees: to
  // 150 degrees 60 or more of them (the clip's pose there is a hair past it), each with its
  // share of the percentage, so a long re-track shows progress; and so does frame 0 of a
  // sequence that starts there.
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  StopAfter never(1 << 30);
  std::vector<glm::vec3> out;
  const PoseAtFrame held = [](int) { return foldAt(60); };
  d.deformFrame(-1, held, out, never);  // a frame below 0: the lone pose, from the bind pose
  ASSERT_GE(never.percents.size(), 60u);
  EXPECT_LE(never.percents.size(), 61u);
  EXPECT_TRUE(std::is_sorted(never.percents.begin(), never.percents.end()));
  EXPECT_EQ(never.percents.front(), 0);
  EXPECT_GE(never.percents.back(), 98);  // where the last sub-step starts
  EXPECT_LT(never.percents.back(), 100);
  ImplicitDeformer fromBind(arm().rig, arm().fields, trackingParams());
  StopAfter frames(1 << 30);
  fromBind.deformFrame(1, held, out, frames);
  EXPECT_TRUE(std::is_sorted(frames.percents.begin(), frames.percents.end()));
  EXPECT_GT(frames.percents.size(), 60u);  // frame 0's sub-steps and frame 1's hold
  EXPECT_LT(frames.percents.back(), 100);
}

TEST(IsoTracker, ASequenceStopsInsideAFrameWhenItsProgressAsks) {
  // One far frame is a long track: the stop comes between its sub-steps, with no percentage
  // given (those are the caller's, of its frames), and the checkpoints stay.
  std::vector<glm::vec3> whole;
  ImplicitDeformer reference(arm().rig, arm().fields, trackingParams());
  reference.deformFrame(40, foldAt, whole);
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  StopAfter stop(30);  // about frame 29, past frame 16's checkpoint (a poll a sub-step)
  size_t visited = 0;
  EXPECT_THROW(d.deformFrames(
                   {40}, foldAt, [&](size_t, const std::vector<glm::vec3>&) { ++visited; }, stop),
               Cancelled);
  EXPECT_EQ(visited, 0u);
  EXPECT_TRUE(stop.percents.empty());
  const size_t made = d.correctionCount();
  std::vector<glm::vec3> out;
  d.deformFrame(40, foldAt, out);
  EXPECT_TRUE(sameBytes(out, whole));
  // Resumed from a checkpoint: fewer corrections than the whole track from the bind pose.
  EXPECT_LT(d.correctionCount() - made, reference.correctionCount());
}

TEST(IsoTracker, LargeStepsAreSubStepped) {
  // One request from the bind pose straight to 165 degrees tracks through 17 steps of at most 10
  // degrees: the same as tracking those steps by hand, the 16 on the way without the fold
  // relaxation (TrackingStep::between), and the pose asked for with it.
  ImplicitDeformer d(arm().rig, arm().fields, trackingParams());
  IsoTracker tracker(arm().rig, d);
  ImplicitSkinningParams unrelaxed = trackingParams();
  unrelaxed.correction.foldRelaxation = false;
  ImplicitDeformer w(arm().rig, arm().fields, unrelaxed);
  IsoTracker onTheWay(arm().rig, w);
  const Pose target = foldAt(66);
  TrackingState direct = tracker.bindState();
  const size_t before = d.correctionCount();
  tracker.track(direct, target);
  EXPECT_GE(d.correctionCount() - before, 17u);
  TrackingState byHand = tracker.bindState();
  const Pose from = byHand.pose;
  for (int i = 1; i <= 16; ++i)
    onTheWay.track(byHand, interpolatePose(from, target, i / 17.0));
  tracker.track(byHand, target);
  EXPECT_TRUE(sameBytes(direct.positions, byHand.positions));
  // All 17 with it is another skin.
  TrackingState relaxed = tracker.bindState();
  for (int i = 1; i <= 17; ++i)
    tracker.track(relaxed, interpolatePose(from, target, i / 17.0));
  EXPECT_FALSE(sameBytes(direct.positions, relaxed.positions));
}

TEST(IsoTracker, CountsOneCorrectionPerStep) {
  // Stateless: one a pose. Tracking a lone pose from the bind pose to 25 degrees: ceil(25 / 3)
  // sub-steps (tracking.bind_step_degrees 3, off the turn's multiples); the same change from a
  // state, ceil(25 / 10) (tracking.max_step_degrees).
  ImplicitDeformer s(arm().rig, arm().fields, statelessParams());
  std::vector<glm::vec3> out;
  s.deform(foldAt(10), out);
  s.deform(foldAt(20), out);
  EXPECT_EQ(s.correctionCount(), 2u);
  ImplicitSkinningParams thirds = trackingParams();
  thirds.tracking.bindStepDegrees = 3.0;
  ImplicitDeformer t(arm().rig, arm().fields, thirds);
  t.deform(foldAt(10), out);
  EXPECT_EQ(t.correctionCount(), 9u);
  IsoTracker tracker(arm().rig, t);
  TrackingState state = tracker.bindState();
  tracker.track(state, foldAt(10));
  EXPECT_EQ(t.correctionCount(), 12u);
}

TEST(IsoTracker, ReturnsToRestAfterTheFold) {
  const Rig& rig = arm().rig;
  const double diagonal = rig.boundingDiagonal();
  for (const double blend : {30.0, 0.0}) {
    ImplicitSkinningParams p = trackingParams();
    p.tracking.restBlendDegrees = blend;
    ImplicitDeformer d(rig, arm().fields, p);
    IsoTracker tracker(rig, d);
    TrackingState state = tracker.bindState();
    for (int f = 0; f <= 66; ++f)
      tracker.track(state, foldAt(f));
    for (int f = 66; f >= 0; --f)  // back along the clip
      tracker.track(state, foldAt(f));
    tracker.track(state, bindPose(rig));
    const double worst = test::farthestFromRest(rig, state.positions);
    std::printf(
        "rest_blend_degrees %4.0f: back at the bind pose, farthest vertex %.3g of the "
        "diagonal from rest\n",
        blend, worst / diagonal);
    if (blend > 0.0) {
      EXPECT_LT(worst, 1e-4 * diagonal);
    }
  }
}

// The confidence scales a tracked correction from the pose's base skinning, not from the tracked
// start: corrected again from its own result at the same pose, skin the fields explain only in
// part stays where it is. (Scaled from the start, c of the rest of the way was added each time,
// and after 20 frames of Robot_Punch a forearm plate's edges were 3 times their rest length.)
TEST(IsoTracker, ConfidenceDoesNotCompound) {
  ImplicitSkinningParams p = trackingParams();
  p.correction.confidenceIsoFull = 0.0;  // most of the arm partly trusted
  p.correction.confidenceIsoZero = 0.05;
  // The edge restoration slides the skin shown along itself each time it is given; the tracker
  // never starts a step from the skin shown (it carries the skin before it), so it is left out
  // here, where the shown skin is fed back to measure the scaling alone.
  p.correction.edgeRestorationIterations = 0;
  ImplicitDeformer d(arm().rig, arm().fields, p);
  const std::vector<glm::mat4> skinning = skinningMatrices(arm().rig, foldAt(40));  // 100 deg
  std::vector<glm::vec3> base, once, twice;
  skinDqs(arm().rig, skinning, base);
  const std::vector<int16_t> noContact(d.representatives().size(), -1);
  const TrackingStep step{noContact, base};
  d.correct(skinning, base, once, &step);
  const std::vector<Correction> first = d.lastCorrections();
  d.correct(skinning, once, twice, &step);
  size_t checked = 0;
  double worst = 0.0, sum = 0.0;
  for (size_t v = 0; v < base.size(); ++v) {
    const double moved = glm::distance(once[v], base[v]);
    if (!(first[v].confidence < 0.9f) || first[v].stop == StopReason::Contact ||
        d.lastCorrections()[v].stop == StopReason::Contact || moved < 0.01)
      continue;
    ++checked;
    const double again = glm::distance(twice[v], once[v]) / moved;
    worst = std::max(worst, again);
    sum += again;
  }
  std::printf(
      "%zu partly trusted vertices corrected by 0.01 or more; corrected again, they move %.3g "
      "of their correction on average, %.3g at most\n",
      checked, sum / std::max<size_t>(checked, 1), worst);
  ASSERT_GT(checked, 20u);
  EXPECT_LT(sum / static_cast<double>(checked), 0.3);  // 0.56 when scaled from the start
}

}  // namespace
}  // namespace isoskin
