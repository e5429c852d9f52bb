#pragma once
// The implicit-skinning deformer (Vaillant et al. 2013, Sec. 4.3-4.4; DESIGN.md "Correction (per
// frame)", "Do no harm"): base skinning (DQS by default, or LBS), then every vertex is pulled
// back to its rest iso value of its own bones' posed fields (skin_binding.h: the bones that move
// it and their neighbours; the composition of global_field.h over them), stopping at contacts
// with those and with every other bone's field, with tangential relaxation between the rounds
// of the march, a smoothing of the contact regions, and at the end the displacement from the
// base scaled by the vertex's confidence and smoothed (displacement_smoothing.h), the volume
// kept (volume_guard.h), skin kept from crossing skin (intersection_guard.h), skin that crosses
// skin from past a crease put back on its side (side_repair.h), folds of the skin through
// itself smoothed apart (fold_relaxation.h), crossings parted (crossing_push.h), spikes
// smoothed (spike_smoothing.h) and edge lengths given back (edge_restoration.h).
//
// Frames and units: positions in and out in the model frame (rig.h), posed; field values are
// dimensionless (1/2 on a bone's surface, 1 inside), gradients point inward. Lengths in the
// parameters are relative to the radius r of the vertex's dominant bone's field.
//
// Skin without any own field, or with confidence 0, is not moved by the fields (stop reasons
// flat_gradient and low_confidence); only the fold relaxation may still smooth it out of a fold
// of the base skin (Correction::unfolded). A component bound to one bone has that bone alone, so it
// moves rigidly until another bone's field presses into it.
//
// Per frame, per welded vertex, in rounds (correction.rounds, each up to steps_per_round steps):
//  - march p += sigma (iso - f) grad f / |grad f|^2, the step clamped to step_clamp r; a step
//    over the iso value is refined by bisection; stops: converged (|f - iso| < epsilon, also a
//    vertex that starts there: one evaluation), flat gradient, a step that makes it worse, the
//    iteration limit, and contact:
//    - the gradient turned past contact_degrees since the previous step (the vertex met another
//      bone's surface): bisection finds the turn, and the vertex stays on its own side of it;
//    - interpenetration: another bone's field exceeds the field of the vertex's home bone (the
//      own bone that dominated it at rest) where their gradients differ by more than
//      penetration_degrees: Newton steps on f_other - f_home put it on the contact surface. The
//      other bone is an obstacle (not an own bone) once its field exceeds the own fields by
//      obstacle_tolerance more than at rest, checked first, also for a vertex on its iso value;
//      else the own bone whose field wins;
//    a contact vertex keeps contact_gap r to that surface, on its own side;
//  - between rounds, tangential relaxation toward the mean-value centroid of the one-ring
//    (weights at rest, mean_value_weights.h), or with relaxation_target = arap toward the rest
//    one-ring rotated onto the posed one (arap_target.h), strength mu = 1 - (|f - iso| - 1)^4,
//    for vertices not on their iso value and not stopped for good; they march again in the
//    next round;
//  - then smoothing_iterations of uniform Laplacian smoothing weighted 1 on contact vertices and
//    halved each ring for smoothing_rings rings, and the vertices around them march back;
//  - at the end, the displacement from the base times the confidence, smoothed over
//    displacement_smoothing rounds with contact and untouched vertices held;
//  - a closed piece left below its rest volume gets back what the inward corrections off
//    contact took, and what the contacts pressed flat bulges out around them up to the base
//    skin's volume (volume_guard.h; in tracking mode against this pose's base skinning, not
//    the tracked start);
//  - last, where the correction made skin cross skin that the base skinning kept apart, it is
//    taken back on those vertices, halved and then undone (intersection_guard.h): a bulge
//    first, then the correction; what it took back of the bulge goes out again from the
//    contacts with the vertices it moved held, and what that makes cross is taken back.
//    Nothing crosses that the base does not cross; in tracking mode
//    (whose start is the last frame, not a skinning) the vertices held at an own bone's crease
//    are not taken back (their start went through the crease);
//  - then the side repair (side_repair.h), in up to side_repair_rounds rounds: a corner of a
//    pair that crosses, lying past the surface where its home bone's field equals that of an
//    own bone it led at rest, goes onto that surface on its own side (the Newton steps of the
//    interpenetration rule, at any gradient angle), and the guard takes back what that makes
//    cross;
//  - then where a piece of skin still crosses itself within fold_span rings (the base skinning's
//    own folds, which the fields cannot undo: the vertices sit deep in their own fields, where
//    the gradient is flat), the fold is smoothed toward the rest shape's one-rings, kept only
//    where every fold of a piece came apart, no edge stretched past the spike limit (max_stretch
//    times the base's worst), and never adding a crossing; the volume it took is given back
//    (fold_relaxation.h);
//  - last, the crossing push (crossing_push.h), in up to crossing_push_rounds rounds: a corner of
//    a pair that still crosses, on the other side of the other triangle's plane than at rest,
//    goes back along that plane's normal to its rest side, kept where the mean distortion of its
//    one-ring's edges does not grow or stays within crossing_push_stretch of the base
//    skinning's, and the guard takes back what that makes cross; rigid components never move.
//    It parts what the fields cannot: skin they do not explain (confidence 0), sides they did
//    not set apart at rest. In tracking mode the next step carries the skin before the push;
//  - then (spike_smoothing.h), in up to spike_rounds rounds: a corrected vertex with a
//    one-ring edge distorted more than spike_excess beyond the same edge of the base skinning,
//    the tip of its spike, takes its neighbours' mean correction where that lowers its
//    one-ring's distortion, the guard takes back what that makes cross, and the volume it took
//    goes out again from the contacts; not carried either;
//  - last of all, in tracking mode (edge_restoration.h), one global as-rigid-as-possible solve of
//    edge_restoration_iterations conjugate-gradient steps: the skin slides along itself back
//    toward its rest edge lengths, held across itself (edge_restoration_normal_hold) and at its
//    contacts; the volume it took goes back as after the spike smoothing and the guard takes
//    back what it makes cross; not carried either.
//
// correction.mode = tracking starts each frame from the previous one instead (iso_tracker.h):
// deform() then tracks from the bind pose to the pose, deformFrame() along the sequence's
// frames through a cache of states; a vertex in contact the frame before stays on its own side
// of that bone's surface (Newton steps back to it when the carry took it through), and skin
// its home bone clearly owned at rest keeps to its side of an own bone's surface at any
// gradient angle (tracking.side_lead), checked before convergence at every step. The
// confidence then scales the correction from this pose's base skinning, not from the start.
//
// All the work is on welded vertices (Rig::welding), so seam duplicates get the same position
// and the relaxation sees the real one-rings. Parallel (TBB) and deterministic: every pass
// reads the previous pass's buffer and writes another, so the result does not depend on the
// number of threads or on scheduling.
//
// Use:
//   ImplicitDeformer d(rig, fitAndBakeFields(rig, params, progress), params);
//   d.deform(pose, positions);              // like any Deformer
//   d.lastCorrections();                    // one Correction per file vertex, this frame
//   d.restIso();                            // one rest iso value per file vertex

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/base/progress.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/implicit/correction.h"
#include "isoskin/implicit/fold_relaxation.h"
#include "isoskin/implicit/global_field.h"
#include "isoskin/implicit/intersection_guard.h"
#include "isoskin/implicit/mean_value_weights.h"
#include "isoskin/implicit/skin_binding.h"
#include "isoskin/implicit/volume_guard.h"
#include "isoskin/rig/rig.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

class IsoTracker;

/// What a tracking step gives the correction besides its start (iso_tracker.h).
struct TrackingStep {
  const std::vector<int16_t>& priorContact;  ///< per welded vertex: last frame's contact or -1
  const std::vector<glm::vec3>& skinned;     ///< per file vertex: this pose's base skinning
  /// Per file vertex, filled when given: the positions before the crossing push, which the next
  /// step carries (pushed skin carried on crossed at the next step: a knee bent to 172 degrees,
  /// 2 pairs the frame after unpushed, 19 with the push carried; core/implicit/README.md).
  std::vector<glm::vec3>* carried = nullptr;
  /// Per welded vertex, when given: the share of the tracked start (tracking.rest_blend_degrees,
  /// 0 at the bind pose), which scales what a crease allows (skin_binding.h creaseAllowance).
  const std::vector<float>* share = nullptr;
  /// Per welded vertex, filled when given: for a vertex held at a crease with one of its own
  /// bones, the unit normal of that crease at its carried position (grad f_home - grad f_other
  /// normalised, posed model frame, pointing into the home bone); (0, 0, 0) elsewhere.
  std::vector<glm::vec3>* creaseNormals = nullptr;
  /// False for a step whose skin is not shown (a sub-step on the way to the pose asked for):
  /// the stages that only make the skin shown (the crossing push, the final residuals and the
  /// records) are skipped: `out`, lastCorrections and lastBase keep what they held, and what is
  /// carried and lastContacts are the same bytes as a shown step's.
  bool shown = true;
  /// True for a step toward a pose between two the caller asked for (a sub-step of
  /// tracking.max_step_degrees, or the first half of a split step): the fold relaxation is
  /// skipped there, a third of a correction's time (the male's 6.1 ms of 19.9). The poses asked
  /// for, and every frame on a clip's path, shown or not, have it, so which steps skip it depends
  /// on the poses alone and the bytes stay the same whatever path reaches a frame.
  bool between = false;
};

class ImplicitDeformer : public Deformer {
 public:
  /// The rig must outlive the deformer; the fields are kept (they share their grids). Uses
  /// params.composition and params.correction (validated here: InputError naming the key).
  ImplicitDeformer(const Rig& rig, BakedFields fields, const ImplicitSkinningParams& params);
  ~ImplicitDeformer() override;

  std::string name() const override { return "implicit"; }
  /// Stateless: the base skinning of `pose`, corrected. Tracking: tracked from the bind pose.
  void deform(const Pose& pose, std::vector<glm::vec3>& out) override;
  /// Tracking: frame `frame` tracked along poseAt's frames 0, 1, .. frame (iso_tracker.h).
  void deformFrame(int frame, const PoseAtFrame& poseAt, std::vector<glm::vec3>& out) override;
  /// Tracking: deformFrame for each frame, poseAt's poses hashed once (iso_tracker.h).
  void deformFrames(const std::vector<int>& frames, const PoseAtFrame& poseAt,
                    const FrameVisitor& visit, Progress& progress) override;
  /// The same with `progress`: under tracking it gets the percentage of the frames to track,
  /// and a stop it asks for throws Cancelled between sub-steps (a later call resumes from the
  /// states cached on the way).
  void deformFrame(int frame, const PoseAtFrame& poseAt, std::vector<glm::vec3>& out,
                   Progress& progress);
  /// The stateless correction from skinning matrices (skinningMatrices(rig, pose)), any mode.
  void deformSkinning(const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out);
  /// The correction alone: poses the fields with `skinning` and corrects `start` (one posed
  /// position per file vertex, in place of the base skinning; seam duplicates take their
  /// welded vertex's first file vertex). lastBase() becomes `start` (`tracking->skinned` with
  /// `tracking`, and the records are of the correction from it). With `tracking`, the
  /// correction is a tracking step (core/implicit/README.md): a vertex on the side of its last
  /// frame's contact bone goes back to its own side, the side rule applies, and the confidence,
  /// the volume and the spike limit refer to `tracking->skinned`, not to `start`.
  void correct(const std::vector<glm::mat4>& skinning, const std::vector<glm::vec3>& start,
               std::vector<glm::vec3>& out, const TrackingStep* tracking = nullptr);

  /// Per file vertex, for the last deformed frame: what the correction did (displacement from
  /// the base skinning, march steps, stop reason, final |f - iso|). Empty before the first.
  const std::vector<Correction>& lastCorrections() const { return corrections_; }
  /// Per file vertex, the last frame's base-skinned positions (DQS or LBS, model frame), in
  /// either mode (tracking: this pose's, not the tracked start).
  const std::vector<glm::vec3>& lastBase() const { return base_; }
  /// Per file vertex: its rest iso value (the global field at its rest position).
  std::vector<double> restIso() const;
  /// Per welded vertex, the last frame: the other bone of its contact, or -1.
  const std::vector<int16_t>& lastContacts() const { return contacts_; }
  /// Per welded vertex: its first file vertex.
  const std::vector<uint32_t>& representatives() const { return representative_; }
  /// Per welded vertex: the rest iso value.
  const std::vector<double>& weldedRestIso() const { return binding_.iso; }
  /// Per welded vertex: its own bones, rest iso value, rest excess and confidence.
  const SkinBinding& binding() const { return binding_; }

  /// How many corrections (correct() calls) this deformer has made: one per stateless frame;
  /// under tracking one per sub-step and split step (what a tracked frame costs against a
  /// stateless one, isoskin_bench's corrections/frame).
  size_t correctionCount() const { return correctionCount_; }

  const ImplicitSkinningParams& params() const { return params_; }
  const BakedFields& fields() const { return *fields_; }
  /// The global field, posed at the last frame (per-joint operators can be changed on it).
  GlobalField& globalField() { return *field_; }
  const OneRingWeights& ringWeights() const { return rings_; }

 private:
  friend class IsoTracker;  // keeps a cached frame's records and puts them back
  struct Threads;           // per-thread evaluators
  struct State;             // per welded vertex, per frame

  void march(std::vector<State>& state, int round, const TrackingStep* trackingStep);
  void relax(std::vector<State>& state);
  /// `trackingStep` as correct()'s `tracking`: given in tracking mode.
  void smoothContacts(std::vector<State>& state, const TrackingStep* trackingStep);
  /// The smoothings of the skin shown only (not carried): the spike smoothing, then, when
  /// `tracked` (tracking mode), the edge restoration, each with the volume it took given back
  /// and the guard after it. `base` is this pose's base skinning, per welded vertex like the
  /// rest.
  void smoothShown(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                   double stretchLimit, bool tracked, std::vector<glm::dvec3>& positions,
                   std::vector<bool>& guarded, std::vector<bool>& despiked);

  const Rig& rig_;
  ImplicitSkinningParams params_;
  std::unique_ptr<BakedFields> fields_;
  std::unique_ptr<GlobalField> field_;
  std::unique_ptr<Threads> threads_;
  std::vector<uint32_t> representative_;      // per welded vertex: its first file vertex
  SkinBinding binding_;                       // per welded vertex: own bones, iso, confidence
  VertexRows neighbours_;                     // welded one-rings (RestMesh::neighbours)
  OneRingWeights rings_;                      // welded one-rings, mean-value weights at rest
  std::vector<glm::dvec3> rest_;              // per welded vertex, rest frame
  std::unique_ptr<VolumeGuard> volumeGuard_;  // rest volumes of the closed pieces
  std::unique_ptr<IntersectionGuard> intersectionGuard_;  // the welded triangles
  std::unique_ptr<FoldRelaxation> foldRelaxation_;        // the same, and the rest crossings
  std::vector<glm::vec3> base_;                           // per file vertex, last frame
  std::vector<Correction> corrections_;                   // per file vertex, last frame
  std::vector<glm::dvec3> positions_, scratch_;           // per welded vertex
  std::vector<int16_t> contacts_;                         // per welded vertex, last frame
  std::unique_ptr<IsoTracker> tracker_;                   // correction.mode = tracking
  size_t correctionCount_ = 0;
};

}  // namespace isoskin
