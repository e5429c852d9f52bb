#pragma once
// Every tunable of implicit skinning in one struct with its documented default, serialisable to
// JSON so a run is reproducible from a file (DESIGN.md "Architecture"). Lengths marked
// "relative" are fractions of the model's bounding-box diagonal or of a bone's field radius, so
// the same file works on models whose units differ by 100x.

#include <map>
#include <string>

namespace isoskin {

enum class SamplingMode {
  All,     ///< every kept vertex is an HRBF centre (the seed's approach; O(n^3) fit)
  Poisson  ///< a Poisson-disk subset of the kept vertices (the paper's approach)
};

/// Which vertices become HRBF centres (DESIGN.md "Samples").
struct SamplingParams {
  SamplingMode mode = SamplingMode::Poisson;
  /// Target centres per bone in poisson mode (a bone with fewer kept vertices uses them all).
  int perBone = 50;
  /// Culling: a vertex of bone (b0, b1) is kept when h < t < 1 - h, t its parameter along the
  /// bone. The far end of a bone without a child joint is not culled (no joint blends there).
  double h = 0.05;
  /// A bone that keeps fewer vertices than this after culling falls back to all its vertices.
  int minSamples = 8;
  /// `all` mode warns above this many centres per bone (the dense solve is O(n^3)).
  int warnAbove = 2000;
  /// Adds a sample on the bone axis at each culled end, normal along the axis, closing the
  /// piece so the field is a closed surface.
  bool endCaps = true;
  /// How far out the end caps go: this many times the bone's farthest sample distance (its
  /// field radius r at radius_scale 1) beyond where its vertices end, past the joint, so each
  /// field ends in a round cap like a capsule and the fields of a bone and its neighbour overlap
  /// around the joint (the union of two capsules keeps the outer side of a bent joint round).
  /// 0 puts them where the vertices end.
  double capOffset = 1.0;
};

/// The fitted field of each bone and its baked grids (DESIGN.md "Compact support", "Baking").
struct FieldParams {
  /// r = radiusScale x the distance from the bone segment to its farthest sample.
  double radiusScale = 1.0;
  /// Voxels along the longest side of a bone's support box (8..256).
  int resolution = 64;
  /// The HRBF is trusted up to this far (relative to r) outside the capsule and the box that
  /// hold the bone's samples (fields/field_bound.h); beyond, the field falls to 0 within r.
  double boundMargin = 0.25;
};

/// Which operator combines two bones' fields (DESIGN.md "Composition"; field_composition.h).
enum class CompositionOperator {
  Max,    ///< union: max(f1, f2) (sharp crease, no blending)
  Blend,  ///< gradient-based blend (Gourmel et al. 2013): blends where the gradients agree,
          ///< union (contact) where they oppose
};

/// How the bones' fields combine into the global field (field_composition.h).
struct CompositionParams {
  /// Operator between a bone and its parent bone (the pairs that meet at a joint). Bones that
  /// are not parent and child always combine by max, so they can meet in contact.
  CompositionOperator jointOperator = CompositionOperator::Blend;
  /// Per-joint exceptions to joint_operator, keyed by the joint where the two bones meet (the
  /// child's name: "elbow" for the upper arm and the forearm), e.g. {"elbow": "max"}.
  std::map<std::string, CompositionOperator> jointOperators;
  /// Controller curve of the blend: full blend while the angle between the two gradients is
  /// at most blend_degrees, plain union from union_degrees on, smooth in between.
  double blendDegrees = 35.0;
  double unionDegrees = 90.0;
  /// Width of the blend in field units (the bump where f1 = f2 = 1/2 is width / 4).
  double blendWidth = 0.3;
  /// Contact with bulge (Vaillant et al. 2013, Sec. 5): where the gradients oppose (contact),
  /// the field is raised near the other bone's surface, so the skin swells around the crease
  /// and gives back the volume the contact takes.
  bool bulge = true;
  /// Height of the bulge in field units, reached where the other field is 1/2.
  double bulgeHeight = 0.4;
};

/// Base skinning the correction starts from.
enum class BaseMethod {
  Dqs,  ///< dual quaternions (default: at strong twists LBS collapses vertices onto the axis)
  Lbs,
};

/// Where each frame's correction starts (implicit/iso_tracker.h, core/implicit/README.md).
enum class CorrectionMode {
  Stateless,  ///< every frame from the base skinning (Vaillant et al. 2013)
  Tracking,   ///< from the previous frame's corrected skin carried to the new pose (2014; default)
};

/// What the tangential relaxation between the rounds of the march pulls a vertex toward.
enum class RelaxationTarget {
  MeanValue,  ///< the one-ring's centroid under its rest mean-value weights (2013; default)
  Arap,       ///< the rest one-ring rotated as rigidly as possible onto the posed one (2014)
};

/// The per-frame correction (DESIGN.md "Correction (per frame)"; implicit_deformer.h).
struct CorrectionParams {
  /// stateless: a frame depends on its pose alone; tracking: on the path of poses that led to
  /// it (the clip's frames from 0, or the bind pose for a lone pose), see TrackingParams.
  /// Tracking is the default: on every clip of the quality table it has fewer
  /// self-intersections than stateless (core/implicit/README.md, "The real characters").
  CorrectionMode mode = CorrectionMode::Tracking;
  BaseMethod base = BaseMethod::Dqs;
  /// Step of the march p += sigma (iso - f) grad f / |grad f|^2.
  double sigma = 0.35;
  /// Longest step, relative to the radius r of the vertex's dominant bone's field.
  double stepClamp = 0.1;
  /// Converged when |f - iso| < epsilon (field units).
  double epsilon = 1e-3;
  /// Contact: the gradient turned by more than this (degrees) since the previous step.
  double contactDegrees = 55.0;
  /// Interpenetration: where another bone's field exceeds the vertex's own bone's field and
  /// their gradients differ by more than this (degrees), the vertex is inside the other bone
  /// and goes to the contact surface f_own = f_other (a contact stop).
  double penetrationDegrees = 45.0;
  /// A vertex stopped by contact keeps this gap (relative to r) to the contact surface, on its
  /// own side, so the two sides of a crease do not touch.
  double contactGap = 0.01;
  /// A vertex's own bones (implicit/skin_binding.h) are the bones of its influences of at
  /// least this weight and their parent and child bones; every other bone only acts on it
  /// through contact.
  double influenceWeight = 0.05;
  /// Contact with a bone outside the own ones starts once its field exceeds the own field by
  /// this much (field units) more than it did at rest; the vertex is then held where the excess
  /// is just that, so a contact's onset moves nothing.
  double obstacleTolerance = 0.05;
  /// Confidence in the fields at a vertex (skin_binding.h): full while its rest iso value is
  /// within confidence_iso_full of 1/2, none beyond confidence_iso_zero (t_r is flat there and
  /// the field says little about the skin), smooth in between; times full while the field's
  /// outward gradient is within confidence_normal_full_degrees of the mesh normal, none beyond
  /// confidence_normal_zero_degrees. Then capped at a neighbour's plus 1 / (confidence_rings +
  /// 1), so it rises from untrusted to full skin over confidence_rings + 1 edges (no seam
  /// between corrected and uncorrected skin) and is never raised (skin the fields do not
  /// explain is not corrected). Each vertex's correction is scaled by it.
  double confidenceIsoFull = 0.05;
  double confidenceIsoZero = 0.15;
  double confidenceNormalFullDegrees = 30.0;
  double confidenceNormalZeroDegrees = 60.0;
  int confidenceRings = 3;
  /// Flat: |grad f| below this times 1/r (field units per model unit, r of the dominant bone).
  double flatGradient = 1e-3;
  /// March steps per round, rounds, and the total limit per vertex and frame.
  int stepsPerRound = 8;
  int rounds = 4;
  int maxIterations = 32;
  /// Bisection steps when f - iso changes sign along a step.
  int bisectionSteps = 6;
  /// Tangential relaxation between rounds (strength 1 - (|f - iso| - 1)^4), toward
  /// relaxation_target.
  bool relaxation = true;
  RelaxationTarget relaxationTarget = RelaxationTarget::MeanValue;
  /// Laplacian smoothing steps over the contact vertices at the end of the frame, and how many
  /// rings around them its weights diffuse.
  int smoothingIterations = 3;
  int smoothingRings = 2;
  /// Rounds of averaging each corrected vertex's displacement from the base skinning with its
  /// one-ring at the end of the frame (contact vertices and uncorrected ones are held), so one
  /// vertex cannot spike or fold away from its neighbours.
  int displacementSmoothing = 2;
  /// Give each closed piece of skin back the volume the correction took below its rest volume
  /// by undoing part of the inward corrections off contact (implicit/volume_guard.h). Both
  /// modes (tracking: measured against this pose's base skinning).
  bool volumeGuard = true;
  /// How far around the contacts the volume guard gives back, outward, what the contacts pressed
  /// flat, up to the base skin's volume: rounds of one-ring averaging that spread the bulge's
  /// weight from the contact vertices, so it reaches this many rings and falls smoothly (0:
  /// never). At 3 the bulge left ridges along the arm's crease at 120 degrees; at 16 none.
  int volumeBulgeRings = 16;
  /// Take back the correction of the vertices of triangles it made cross (pairs that do not
  /// cross in the base skinning): halved up to intersection_halvings times each, then undone
  /// (implicit/intersection_guard.h). Both modes.
  bool intersectionGuard = true;
  int intersectionHalvings = 3;
  /// Rounds of the side repair after the guards (implicit/side_repair.h; 0: off): a corner of
  /// a crossing pair that lies past the surface where its home bone's field equals another own
  /// bone's, which its home bone led at rest, goes back onto its side, and the intersection
  /// guard takes back what that makes cross. Both modes.
  int sideRepairRounds = 4;
  /// Rounds of the crossing push, the last stage (implicit/crossing_push.h; 0: off): a corner of
  /// a crossing pair that has gone through the other triangle's plane since rest goes back to
  /// its rest side of it, kept where the mean distortion of its one-ring edges grows by at most
  /// crossing_push_stretch, and the intersection guard takes back what that makes cross. Parts
  /// the crossings the fields cannot: skin they do not explain, sides they did not set apart at
  /// rest. Both modes; rigid components are never pushed. Over the 53 clips of the shared
  /// models (README.md, quality) 0.02 parted most and kept every edge target; 0.05 broke one
  /// clip's mean edge target, 0 (no growth at all) left two thirds of one clip's crossings.
  int crossingPushRounds = 4;
  double crossingPushStretch = 0.02;
  /// Rounds of the spike smoothing, after the crossing push (implicit/spike_smoothing.h; 0: off):
  /// a corrected vertex with a one-ring edge distorted (|l / l0 - 1|) more than spike_excess
  /// beyond the same edge in the base skinning takes its neighbours' mean correction where that
  /// lowers its one-ring's distortion, the intersection guard takes back what that makes cross,
  /// and the volume it took goes out again from the contacts. Both modes, the skin shown only
  /// (tracking carries the skin before it). On the quality table's 12 clips, 0.05 lowered the
  /// mean edge distortion on every clip in both modes (horse Sleep under tracking 0.101 to
  /// 0.090, its limit 0.092); 0.1 left Sleep at its limit (core/implicit/README.md).
  int spikeRounds = 4;
  double spikeExcess = 0.05;
  /// Conjugate-gradient steps of the edge restoration, the last stage (implicit/
  /// edge_restoration.h; 0: off): one global as-rigid-as-possible solve over the skin shown, in
  /// which every vertex but the contact-held ones may slide along the skin and is held across it
  /// with edge_restoration_normal_hold times the sum of its edges' weights (1 / l0^2); then the
  /// volume it took goes back and the intersection guard takes back what that makes cross. Tracking
  /// mode only, the skin shown only (the next step carries the skin before it: run before the
  /// guards and carried, it made the fold cross from 137.5 degrees). On the quality table's 12
  /// clips it lowered the mean edge distortion on every clip, below DQS's on 8, and the pairs on 10
  /// (none rose); 1 local step and 30 CG steps did as well as 4 and 60, and a hold of 3 or 30
  /// as 10. In stateless mode it did as much, but left stateless below tracking on robot_Punch
  /// (core/implicit/LIMITS.md).
  int edgeRestorationIterations = 30;
  double edgeRestorationNormalHold = 10.0;
  /// Smooth skin out of the folds where a piece of it crosses itself (implicit/fold_relaxation.h),
  /// after the intersection guard. A fold: two triangles within fold_span edges of each other
  /// that cross. In up to fold_rounds rounds, fold_iterations x 2^round smoothing steps toward
  /// the rest one-ring shape carried by the pose, over the folded triangles' vertices and
  /// fold_rings + round rings around them; kept only as far as they add no crossing, a piece
  /// only where every fold of it came apart and no edge passes max_stretch's limit, its volume
  /// given back. Both modes.
  bool foldRelaxation = true;
  int foldSpan = 4;
  int foldRings = 0;
  int foldIterations = 1;
  int foldRounds = 5;
  /// The spike limit: the intersection guard and the fold relaxation leave no edge distortion
  /// |l / l0 - 1| above max_stretch times the largest of the base skinning's (a vertex taken
  /// back beside one still corrected, a fold smoothed apart by stretching an edge).
  double maxStretch = 1.25;
};

/// Iso-surface tracking (correction.mode = tracking; implicit/iso_tracker.h).
struct TrackingParams {
  /// Between two evaluated poses no joint turns more than this (degrees): a larger change is
  /// split into equal steps of the joints' local transforms (slerp), each one corrected.
  double maxStepDegrees = 10.0;
  /// The same limit (degrees) on the path from the bind pose (a lone pose: --rotate, the posing
  /// sliders; a sequence's first frame), often a far larger change than a frame's. The arm bent
  /// alone to 150 / 155 / 160 / 165 degrees kept 26 / 0 / 169 / 247 crossing pairs in 10-degree
  /// steps, 0 / 0 / 54 / 173 in 2.5-degree steps, the fold clip's frame step
  /// (core/implicit/LIMITS.md, "A lone pose").
  double bindStepDegrees = 2.5;
  /// Return to rest: a vertex whose own bones have turned by theta relative to each other
  /// since the bind pose starts from smoothstep(0, rest_blend_degrees, theta) of the tracked
  /// start plus the rest of the stateless (base skinning) start, so at the bind pose the skin
  /// is its rest shape whatever came before; the same share fades what a crease allows before
  /// it holds a vertex (skin_binding.h creaseAllowance), so that shape is a fixed point. 0
  /// tracks at every angle.
  double restBlendDegrees = 30.0;
  /// Sides of a contact: where a vertex's home bone's field exceeded another own bone's by
  /// more than this at rest (field units), the vertex stays on its side of the surface where
  /// the two are equal once the other overtakes it, whatever the angle of their gradients. At
  /// the sides of a deep fold the two limbs' gradients differ by less than the penetration
  /// angle, their blend wraps both in one envelope, and both skins would converge onto it and
  /// cross. 1 turns it off.
  double sideLead = 0.1;
  /// Carry of skin in contact: a vertex that stopped at a contact the pose before is carried by
  /// its home bone's transform alone, not by its blend of influences, so the skin pressed into
  /// a crease keeps its shape and the contact surface sweeping into it compresses it in order.
  /// (Carried by the blend, rows of one limb's skin with different weights slide along the
  /// contact surface by different amounts every step and fold over each other there.) false
  /// carries every vertex by its blend.
  bool rigidContacts = true;
  /// Carry across a crease: with rigid_contacts, skin held at a crease with one of its own
  /// bones also moves along the crease's normal by half the other bone's motion relative to
  /// its home bone's, where that motion closes the crease, times the vertex's confidence (the
  /// normal is the fields'). That is how the crease moves: where two fields of equal slope meet,
  /// the surface f_home = f_other moves along its normal by the mean of its two bones' motions,
  /// so a joint's crease turns at half the joint's rate. Carried by its home bone alone, the
  /// limb that turns took its skin across the crease by the whole turn (the arm's fold in
  /// 2.5-degree steps: 33, 41 and 249 crossing pairs left at 155, 157.5 and 165 degrees; 0, 0
  /// and 139 with this carry, core/implicit/README.md). Along the crease the skin keeps its home
  /// bone's motion, and an opening crease leaves it with its bone. false: the home bone's
  /// motion alone.
  bool creaseCarry = true;
  /// Split steps: a step whose carried start has two sheets of skin pressed into each other
  /// crossing (a corner of each triangle was in contact with the other's home bone), where
  /// neither the state it comes from nor this pose's base skinning crosses, goes as two half
  /// steps instead, each split again the same way, at most this many times (2: quarters). The
  /// carry moved such skin too far at once, and the correction keeps what its start crosses: the
  /// arm's fold in 2.5-degree steps crossed from 142.5 degrees on without splits, and is
  /// crossing-free to 150 with 2 (core/implicit/README.md, "Large steps and jumps"). 0 never
  /// splits.
  int maxSplits = 2;
  /// The share of the triangles with a corner in contact that such crossing pairs must take for
  /// a step to split (0: any such pair). A folding arm carries 3 to 42% of them across at once,
  /// skin pressed together on characters 0.3 to 7% (a shoulder while clapping at most 3%, a knee
  /// bent to 172 degrees 7%): a cut on a continuum, made for time. At 0 the clapping clip's
  /// tracking took 1.5 to 2.2 times as long, for fewer pairs on some clips and more on others
  /// (core/implicit/README.md, "Large steps and jumps").
  double splitShare = 0.05;
};

struct ImplicitSkinningParams {
  SamplingParams sampling;
  FieldParams field;
  CompositionParams composition;
  CorrectionParams correction;
  TrackingParams tracking;
};

/// Checks every value's range; throws InputError naming `source` and the key ("sampling.h").
void validateParams(const ImplicitSkinningParams& params, const std::string& source);

/// The parameters as a JSON object {"sampling": {...}, "field": {...}, "composition": {...},
/// "correction": {...}, "tracking": {...}}, every key present.
std::string paramsToJson(const ImplicitSkinningParams& params, int indent = 2);

/// Reads JSON text: missing keys keep their defaults; an unknown key, a value of the wrong type
/// or out of range throws InputError naming `source` and the key.
ImplicitSkinningParams paramsFromJson(const std::string& text, const std::string& source);

/// paramsFromJson on a file's contents; missing, unreadable or malformed files throw InputError.
ImplicitSkinningParams loadParams(const std::string& path);

/// "all" or "poisson".
const char* samplingModeName(SamplingMode mode);
/// "max" or "blend".
const char* compositionOperatorName(CompositionOperator op);
/// "dqs" or "lbs".
const char* baseMethodName(BaseMethod method);
/// "stateless" or "tracking".
const char* correctionModeName(CorrectionMode mode);

}  // namespace isoskin
