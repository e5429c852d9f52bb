#pragma once
// Iso-surface tracking (Vaillant et al. 2014; core/implicit/README.md "Tracking"): each frame
// of implicit skinning starts from the previous frame's corrected skin instead of from the
// base skinning, so a vertex that met another limb stays on its side of the contact however
// deep the bend gets.
//
// State (TrackingState): the pose it was corrected at, every vertex's corrected position and
// every welded vertex's contact bone and crease normal. One step to a new pose: each vertex's
// previous position is carried by the change of its blended DQS transform (pulled back to the rest
// frame by the previous pose's, pushed out by the new one's; a vertex that was in contact, by its
// home bone's transform alone: tracking.rigid_contacts, and one held at a crease also across the
// crease by half its two bones' relative motion, as the crease moves: tracking.crease_carry),
// blended toward the stateless start where its own bones are near their bind angles
// (tracking.rest_blend_degrees: the way back to the rest shape), and corrected by
// ImplicitDeformer::correct with the previous contacts. A pose change where a node turns more than
// tracking.max_step_degrees (a lone pose and a sequence's frame 0, from the bind pose:
// tracking.bind_step_degrees) goes in equal interpolated steps, and a step whose carry takes skin
// in contact across other skin pressed into it is halved (tracking.max_splits,
// tracking.split_share).
//
// Canonical paths, so a result does not depend on how it was asked for: a lone pose is tracked
// from the bind pose; frame N of a sequence from the bind pose through frames 0, 1, .. N. States
// are cached (every kCheckpointEvery frames and the last one asked), keyed by frame and by a
// hash of the poses of frames 0 .. N, so a later frame, or the same clip after a jump back,
// resumes from the nearest state of the same sequence at or before it, and a changed sequence
// misses. The correction is deterministic at any thread count, so every path gives the bytes
// of the canonical one. Not thread-safe (one per deformer).

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/progress.h"
#include "isoskin/implicit/correction.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"
#include "isoskin/skinning/deformer.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {

class ImplicitDeformer;
class NewCrossings;
struct RestMesh;

struct TrackingState {
  Pose pose;                         ///< the pose the positions are corrected at
  std::vector<glm::vec3> positions;  ///< per file vertex: corrected, posed model frame
  /// Per file vertex: `positions` after the crossing push (crossing_push.h), the skin shown;
  /// the push is not carried to the next step.
  std::vector<glm::vec3> shown;
  std::vector<int16_t> contacts;  ///< per welded vertex: the other bone of its contact, or -1
  /// Per welded vertex: the normal of the crease it is held at (TrackingStep::creaseNormals).
  std::vector<glm::vec3> creaseNormals;
};

class IsoTracker {
 public:
  static constexpr int kCheckpointEvery = 16;

  /// Both must outlive the tracker; uses the deformer's params().tracking and its correction.
  IsoTracker(const Rig& rig, ImplicitDeformer& deformer);
  ~IsoTracker();

  /// The rest shape at the bind pose (bindPose): where every path starts.
  TrackingState bindState() const;
  /// Tracks `state` to `pose` in sub-steps of at most tracking.max_step_degrees, those on the
  /// way without the fold relaxation (TrackingStep::between). Throws
  /// Cancelled when `progress` asks for a stop before a sub-step (`state` is then the last
  /// sub-step's, a valid start for another pose, its `shown` an earlier pose's).
  void track(TrackingState& state, const Pose& pose, Progress& progress = noProgress());

  /// `pose` tracked from the bind state in sub-steps of at most tracking.bind_step_degrees (no
  /// cache: a posing slider gets the same skin however it was dragged; `progress` gets the
  /// percentage of the sub-steps); `out` is the skin shown
  /// (TrackingState::shown), here and in deformFrame.
  void deform(const Pose& pose, std::vector<glm::vec3>& out, Progress& progress = noProgress());
  /// Frame `frame` of `poseAt`, tracked from the bind pose through frames 0 .. frame (to frame
  /// 0 as `deform` does; frames below 0: from the bind pose straight to it), resuming from the
  /// cache. `progress` gets the percentage of the frames to track; a stop it asks for throws
  /// Cancelled between sub-steps, and the states cached on the way stay (a later call of the same
  /// sequence resumes there). A cached frame asked again is given back with its records, tracking
  /// nothing.
  void deformFrame(int frame, const PoseAtFrame& poseAt, std::vector<glm::vec3>& out,
                   Progress& progress = noProgress());
  /// deformFrame for each of `frames` in order (Deformer::deformFrames), the sequence hashed
  /// once for all of them; `visit` may throw to stop, and a stop `progress` asks for throws
  /// Cancelled between sub-steps (the states cached on the way stay either way). `progress`
  /// gets no percentage: those are the caller's, of its frames.
  void deformFrames(const std::vector<int>& frames, const PoseAtFrame& poseAt,
                    const Deformer::FrameVisitor& visit, Progress& progress);
  /// Number of cached states (for tests).
  size_t cachedStates() const { return cache_.size(); }

 private:
  struct Cached {
    uint64_t key = 0;  // hash of the poses of frames 0 .. frame
    TrackingState state;
    // The deformer's records of that frame (lastCorrections, lastBase, lastContacts): the frame
    // asked again is given back as it was, with nothing tracked (a looped clip's frame 0 would
    // otherwise be tracked from the bind pose again).
    std::vector<Correction> corrections;
    std::vector<glm::vec3> base;
    std::vector<int16_t> lastContacts;
  };
  /// Per frame 0 .. last of `poseAt` (none for last < 0): the hash of the poses of frames
  /// 0 .. f, the key of f's cached state. 8 bytes a frame: the poses are not kept (a tracked
  /// frame evaluates its pose again). Throws Cancelled when `progress` asks for a stop.
  static void hashSequence(const PoseAtFrame& poseAt, int last, Progress& progress,
                           std::vector<uint64_t>& keys);
  /// deformFrame of `frame` from the cache, `keys` from hashSequence up to it or further.
  void deformAt(int frame, const PoseAtFrame& poseAt, const std::vector<uint64_t>& keys,
                std::vector<glm::vec3>& out, Progress& progress);
  /// One sub-step: correct at `pose` from `state` carried there; when the carried start has
  /// pairs of crossing triangles each with a corner that was in contact with the other's home
  /// bone, crossing neither in `state` nor in this pose's base skinning, over at least
  /// tracking.split_share of the triangles in contact, and `splits` > 0: two half steps
  /// instead, each with splits - 1.
  /// `shown` false: the skin shown, TrackingState::shown, and the deformer's records are not
  /// made (TrackingStep::shown), for a step nobody sees. `between`: a step toward an
  /// interpolated pose (TrackingStep::between).
  void step(TrackingState& state, const Pose& pose, int splits, bool shown, bool between);
  /// Whether `start` (per file vertex) has such a pair; `skinned`: the pose's base skinning.
  bool carryCrosses(const TrackingState& state, const std::vector<glm::vec3>& start,
                    const std::vector<glm::vec3>& skinned);
  /// track in sub-steps of at most `maxStepDegrees` (deform and a sequence's frame 0:
  /// tracking.bind_step_degrees; else tracking.max_step_degrees), making the skin shown only when
  /// `shown` (then `state.shown` is the pose's; else it keeps an earlier step's, and only
  /// `positions` and `contacts` move on). Before each sub-step `progress` is polled with its share
  /// of percentFrom .. percentTo (none when percentFrom < 0).
  void trackTo(TrackingState& state, const Pose& pose, Progress& progress, bool shown,
               double maxStepDegrees, int percentFrom = -1, int percentTo = -1);
  /// Keeps `frame` in the cache besides the checkpoints, in place of the one kept before.
  void keepLast(int frame);

  const Rig& rig_;
  ImplicitDeformer& deformer_;
  std::vector<std::vector<int>> ownJoints_;  // per welded vertex: the joints of its own bones
  std::vector<int> homeJoint_;               // per welded vertex: its home bone's joint, or -1
  std::vector<int> boneJoint_;               // per bone of the fields: its joint
  std::shared_ptr<const RestMesh> mesh_;
  std::unique_ptr<NewCrossings> crossings_;  // only with tracking.max_splits > 0
  std::map<int, Cached> cache_;
  // The last step's pose, its skinning matrices and DQS transforms (empty when not kept).
  Pose lastPose_;
  std::vector<glm::mat4> lastBefore_;
  std::vector<BlendedTransform> lastFrom_;
  int lastFrame_ = -1;  // the cached frame kept besides the checkpoints
};

}  // namespace isoskin
