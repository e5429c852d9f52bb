#include "isoskin/implicit/implicit_deformer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/enumerable_thread_specific.h>

#include "deformer_state.h"
#include "for_each_welded.h"
#include "isoskin/base/error.h"
#include "isoskin/implicit/contact_surface.h"
#include "isoskin/implicit/crossing_push.h"
#include "isoskin/implicit/displacement_smoothing.h"
#include "isoskin/implicit/iso_tracker.h"
#include "isoskin/implicit/side_repair.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
struct ImplicitDeformer::Threads {
  struct Local {
    GlobalField::Evaluator eval;
    std::vector<uint16_t> candidates;
  };
  explicit Threads(const GlobalField& field)
      : local([&field] {
          return Local{GlobalField::Evaluator(field), {}};
        }) {}
  tbb::enumerable_thread_specific<Local> local;
};

ImplicitDeformer::ImplicitDeformer(const Rig& rig, BakedFields fields,
                                   const ImplicitSkinningParams& params)
    : rig_(rig), params_(params), fields_(std::make_unique<BakedFields>(std::move(fields))) {
  validateParams(params_, "parameters");
  field_ = std::make_unique<GlobalField>(rig, *fields_, params_.composition);
  for (const auto& [joint, op] : params_.composition.jointOperators) {
    if (rig.findJoint(joint) < 0)
      throw InputError("parameters", "composition.joint_operators names '" + joint +
                                         "', which is not a joint of '" + rig.name + "'");
    field_->setJointOperator(rig, joint, op);
  }
  threads_ = std::make_unique<Threads>(*field_);

  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  representative_ = mesh->representative;
  neighbours_ = mesh->neighbours;
  binding_ = bindSkin(rig, *mesh, *field_, params_.correction);
  rest_.assign(mesh->positions.begin(), mesh->positions.end());
  rings_ = meanValueWeights(*mesh, rest_, binding_.normals);
  volumeGuard_ = std::make_unique<VolumeGuard>(*mesh);
  // One search of the pairs that cross at rest, for both.
  const NewCrossings crossings(*mesh);
  intersectionGuard_ = std::make_unique<IntersectionGuard>(*mesh, crossings);
  foldRelaxation_ = std::make_unique<FoldRelaxation>(rig_, *mesh, crossings);
  if (params_.correction.mode == CorrectionMode::Tracking)
    tracker_ = std::make_unique<IsoTracker>(rig_, *this);
}

ImplicitDeformer::~ImplicitDeformer() = default;

std::vector<double> ImplicitDeformer::restIso() const {
  std::vector<double> out(rig_.vertexCount());
  for (size_t v = 0; v < out.size(); ++v)
    out[v] = binding_.iso[rig_.welding.toWelded[v]];
  return out;
}

void ImplicitDeformer::deform(const Pose& pose, std::vector<glm::vec3>& out) {
  if (tracker_) return tracker_->deform(pose, out);
  deformSkinning(skinningMatrices(rig_, pose), out);
}

void ImplicitDeformer::deformFrame(int frame, const PoseAtFrame& poseAt,
                                   std::vector<glm::vec3>& out) {
  deformFrame(frame, poseAt, out, noProgress());
}

void ImplicitDeformer::deformFrame(int frame, const PoseAtFrame& poseAt,
                                   std::vector<glm::vec3>& out, Progress& progress) {
  if (tracker_) return tracker_->deformFrame(frame, poseAt, out, progress);
  deform(poseAt(frame), out);
}

void ImplicitDeformer::deformFrames(const std::vector<int>& frames, const PoseAtFrame& poseAt,
                                    const FrameVisitor& visit, Progress& progress) {
  if (tracker_) return tracker_->deformFrames(frames, poseAt, visit, progress);
  Deformer::deformFrames(frames, poseAt, visit, progress);
}

void ImplicitDeformer::march(std::vector<State>& state, int round,
                             const TrackingStep* trackingStep) {
  const CorrectionParams& c = params_.correction;
  const double cosContact = std::cos(glm::radians(c.contactDegrees));
  const double cosOppose = std::cos(glm::radians(c.penetrationDegrees));
  const bool lastRound = round + 1 == c.rounds;
  const bool tracking = trackingStep != nullptr;
  const std::vector<float>* share = tracking ? trackingStep->share : nullptr;
  forEachWelded(state.size(), threads_->local, [&](size_t w, Threads::Local& local) {
    State& s = state[w];
    if (!s.active) return;
    const double iso = binding_.iso[w];
    const double radius = binding_.radius[w];
    const double maxStep = c.stepClamp * radius;
    const double flat = c.flatGradient / radius;
    const double gap = c.contactGap * radius;
    const ContactProjection projection = contactProjection(c, radius);
    const std::vector<uint16_t>& ownBones = binding_.bones[w];
    glm::dvec3 p = positions_[w];
    field_->candidates(p, (c.stepsPerRound + 1) * maxStep, local.candidates);
    auto eval = [&](const glm::dvec3& x) { return local.eval.evaluate(x, ownBones); };
    GlobalSample at = eval(p);
    glm::dvec3 prevP = p;      // the position of the previous step
    GlobalSample atPrev = at;  // and the field there
    auto turned = [&](const glm::dvec3& grad) {
      return glm::dot(grad, s.prevGrad) <
             cosContact * std::sqrt(glm::dot(grad, grad) * glm::dot(s.prevGrad, s.prevGrad));
    };
    // Interpenetration: another bone's field exceeds the field of the vertex's home bone where
    // their gradients oppose (a crease between own bones, or an obstacle: a bone outside the
    // own ones whose field reaches farther into the vertex than at rest). The vertex belongs on
    // the contact surface, on its own side: f_home = f_other for a crease, f_other - f_home =
    // its rest excess + obstacle_tolerance for an obstacle (where that contact starts). Newton
    // steps on f_other - f_home to that target, then the gap. Returns false (and leaves x) when
    // this is not a contact; with `obstaclesOnly`, only obstacles count.
    const int home = binding_.home[w];
    const double obstacleLimit = binding_.excess[w] + c.obstacleTolerance;
    auto inContact = [&](glm::dvec3& x, GlobalSample& atX, bool obstaclesOnly, int forced) {
      int otherBone = forced;
      double obstacle = 0.0;
      for (const uint16_t b : local.candidates) {
        if (forced >= 0) break;
        if (ownsBone(binding_, w, b)) continue;
        const double v = local.eval.boneField(b, x).value;
        if (v > obstacle) {
          obstacle = v;
          otherBone = b;
        }
      }
      if (forced < 0 && (otherBone < 0 || !(obstacle > atX.value + obstacleLimit))) {
        if (obstaclesOnly) return false;
        otherBone = atX.bone;
      }
      if (home < 0 || otherBone < 0 || otherBone == home) return false;
      // The surface a contact holds the vertex to: where the other field exceeds the home one by
      // as much as it may before contact starts, so the onset moves nothing (onto f_other =
      // f_home, a mannequin's thigh vertex jumped 5 edge lengths; at the bind pose, tracking
      // moved the Fox's skin by 0.9% of the diagonal).
      const int ownIndex = ownBoneIndex(binding_, w, static_cast<uint16_t>(otherBone));
      const double target =
          ownIndex < 0 ? obstacleLimit : creaseAllowance(binding_, w, ownIndex, c.epsilon, share);
      // Tracking: skin the home bone clearly owned at rest keeps to its side at any angle.
      const bool side = tracking && ownIndex >= 0 &&
                        binding_.lead[w][static_cast<size_t>(ownIndex)] > params_.tracking.sideLead;
      const size_t other = static_cast<size_t>(otherBone);
      FieldSample own = local.eval.boneField(static_cast<size_t>(home), x);
      FieldSample oth = local.eval.boneField(other, x);
      // Past the contact surface only: a prior obstacle contact whose vertex is back on its
      // side (excess below the target) is not pulled to the obstacle.
      if (!(oth.value - own.value > target) || !(glm::length(own.gradient) > flat) ||
          (!side && glm::dot(own.gradient, oth.gradient) >=
                        cosOppose * glm::length(own.gradient) * glm::length(oth.gradient)))
        return false;
      x = ontoContactSurface(local.eval, static_cast<size_t>(home), other, x, own, oth, target,
                             projection);
      atX = eval(x);
      s.contactBone = static_cast<int16_t>(otherBone);
      return true;
    };
    // Tracking: a vertex in contact the frame before keeps to its own side of that surface.
    const int prior = tracking && round == 0 ? trackingStep->priorContact[w] : -1;
    bool stopped = false;
    for (int step = 0; step < c.stepsPerRound; ++step) {
      const double r = iso - at.value;
      // A vertex on its iso value can still be inside an obstacle (its own fields do not see
      // it), so obstacles are checked before convergence.
      // Tracking also checks the sides before convergence: a carried vertex can sit on its
      // iso value on the other bone's side.
      if ((step == 0 && prior >= 0 && inContact(p, at, false, prior)) ||
          ((step == 0 || tracking) && inContact(p, at, !tracking, -1))) {
        s.stop = StopReason::Contact;
        stopped = true;
        break;
      }
      if (std::abs(r) < c.epsilon) {
        s.stop = StopReason::Converged;
        stopped = true;
        break;
      }
      const double g2 = glm::dot(at.gradient, at.gradient);
      if (!(std::sqrt(g2) > flat)) {
        s.stop = StopReason::FlatGradient;
        stopped = true;
        break;
      }
      if (!tracking && inContact(p, at, false, -1)) {
        s.stop = StopReason::Contact;
        stopped = true;
        break;
      }
      if (s.hasPrev && turned(at.gradient)) {
        // The gradient turned: the last step crossed into another bone's surface. Go back to
        // the last point before the turn (bisection on the segment), so the vertex stays on its
        // own side of the contact surface and the two sides of a crease do not cross.
        glm::dvec3 a = prevP, b = p;
        GlobalSample atA = atPrev, atB = at;
        for (int k = 0; k < c.bisectionSteps; ++k) {
          const glm::dvec3 m = 0.5 * (a + b);
          const GlobalSample atM = eval(m);
          if (turned(atM.gradient)) {
            b = m;
            atB = atM;
          } else {
            a = m;
            atA = atM;
          }
        }
        // Of the two sides of the turn, keep the one where the vertex's own bone (the one
        // that dominated it at rest) gives the field: a vertex that started inside the other
        // bone has just come out of it, one that started outside must not go in.
        // Either way it keeps a small gap to the contact surface, so the two sides of a
        // crease do not touch.
        const bool before = atA.bone == home || atB.bone != home;
        const double moved = glm::length(p - prevP);  // 0 when the turn is at a round's start
        const glm::dvec3 along = moved > 0.0 ? (p - prevP) / moved : glm::dvec3(0.0);
        p = before ? a - gap * along : b + gap * along;
        s.contactBone = static_cast<int16_t>(before ? atB.bone : atA.bone);
        at = eval(p);
        s.stop = StopReason::Contact;
        stopped = true;
        break;
      }
      if (s.iterations >= c.maxIterations) {
        s.stop = StopReason::MaxIterations;
        stopped = true;
        break;
      }
      // p += sigma (iso - f) grad f / |grad f|^2 (grad f points inward: f < iso moves in).
      glm::dvec3 d = (c.sigma * r / g2) * at.gradient;
      const double len = glm::length(d);
      if (len > maxStep) d *= maxStep / len;
      const glm::dvec3 q = p + d;
      const GlobalSample atQ = eval(q);
      ++s.iterations;
      s.prevGrad = at.gradient;
      s.hasPrev = true;
      prevP = p;
      atPrev = at;
      const double rq = iso - atQ.value;
      if ((rq < 0.0) != (r < 0.0) && rq != 0.0) {
        // The iso value lies between p and q: bisection, keeping the end nearest to it.
        glm::dvec3 a = p, b = q;
        double ra = r;
        GlobalSample best = std::abs(rq) < std::abs(r) ? atQ : at;
        glm::dvec3 bestP = std::abs(rq) < std::abs(r) ? q : p;
        for (int k = 0; k < c.bisectionSteps; ++k) {
          const glm::dvec3 m = 0.5 * (a + b);
          const GlobalSample atM = eval(m);
          const double rm = iso - atM.value;
          if (std::abs(rm) < std::abs(iso - best.value)) {
            best = atM;
            bestP = m;
          }
          if ((rm < 0.0) == (ra < 0.0)) {
            a = m;
            ra = rm;
          } else {
            b = m;
          }
        }
        p = bestP;
        at = best;
        continue;
      }
      if (std::abs(rq) > std::abs(r)) {
        s.stop = StopReason::WorseStep;  // stay where it was
        stopped = true;
        break;
      }
      p = q;
      at = atQ;
    }
    if (!stopped) s.stop = StopReason::MaxIterations;
    // Contact, flat gradients and the iteration limit end the vertex's march for this frame; a
    // converged vertex rests until the relaxation moves it; a worse step tries again next round.
    if (s.stop == StopReason::Converged ||
        (sticky(s.stop) &&
         (s.stop != StopReason::MaxIterations || lastRound || s.iterations >= c.maxIterations)))
      s.active = false;
    positions_[w] = p;
    s.f = at.value;
    s.grad = at.gradient;
    s.cached = true;
  });
}

void ImplicitDeformer::deformSkinning(const std::vector<glm::mat4>& skinning,
                                      std::vector<glm::vec3>& out) {
  std::vector<glm::vec3> base;
  (params_.correction.base == BaseMethod::Dqs ? skinDqs : skinLbs)(rig_, skinning, base);
  correct(skinning, base, out);
}

void ImplicitDeformer::correct(const std::vector<glm::mat4>& skinning,
                               const std::vector<glm::vec3>& start, std::vector<glm::vec3>& out,
                               const TrackingStep* tracking) {
  const CorrectionParams& c = params_.correction;
  if (start.size() != rig_.vertexCount() ||
      (tracking && (tracking->skinned.size() != start.size() ||
                    tracking->priorContact.size() != representative_.size() ||
                    (tracking->share && tracking->share->size() != representative_.size()))))
    throw std::invalid_argument(
        "ImplicitDeformer::correct: one start position per vertex (tracking: and one base "
        "position per vertex, one prior contact and share per welded vertex)");
  ++correctionCount_;
  field_->setPose(skinning);
  const size_t n = representative_.size();
  positions_.resize(n);
  for (size_t w = 0; w < n; ++w)
    positions_[w] = glm::dvec3(start[representative_[w]]);

  std::vector<State> state(n);
  // Skin without fields keeps its base position, and so does skin the fields do not explain.
  for (size_t w = 0; w < n; ++w) {
    if (binding_.bones[w].empty()) {
      state[w].active = false;
      state[w].stop = StopReason::FlatGradient;
    } else if (binding_.confidence[w] == 0.0f) {
      state[w].active = false;
      state[w].stop = StopReason::LowConfidence;
    }
  }
  for (int round = 0; round < c.rounds; ++round) {
    march(state, round, tracking);
    if (round + 1 < c.rounds && c.relaxation) relax(state);
  }
  smoothContacts(state, tracking);
  std::vector<glm::dvec3> base(n);
  std::vector<bool> held(n);
  for (size_t w = 0; w < n; ++w) {
    base[w] = glm::dvec3(start[representative_[w]]);
    held[w] = state[w].stop == StopReason::Contact;
  }
  const std::vector<glm::dvec3> marched = positions_;
  // The confidence scales the whole correction, from this pose's base skinning: from a tracked
  // start, already corrected, it compounded frame after frame (a robot's forearm edges at 3
  // times their rest length after 20 frames of Robot_Punch).
  std::vector<glm::dvec3> skinnedBase;
  if (tracking) {
    skinnedBase.resize(n);
    for (size_t w = 0; w < n; ++w)
      skinnedBase[w] = glm::dvec3(tracking->skinned[representative_[w]]);
  }
  const std::vector<glm::dvec3>& skinnedOrBase = tracking ? skinnedBase : base;
  smoothDisplacements(neighbours_, skinnedOrBase, binding_.confidence, held,
                      c.displacementSmoothing, positions_);
  std::vector<bool> guarded(n), unfolded(n);
  std::vector<glm::dvec3> unbulged;  // what skin crossing skin gives back first
  if (c.volumeGuard) {
    // Tracking measures the volume against this pose's base skinning too (its start may have
    // lost volume already), and all the guard moves is given back first where skin crosses
    // skin: the start is no crossing-free reference, so crossings it has stay allowed.
    if (tracking) unbulged = positions_;
    volumeGuard_->apply(skinnedOrBase, held, positions_);
    if (!tracking) unbulged = positions_;
    volumeGuard_->bulge(skinnedOrBase, held, c.volumeBulgeRings, positions_);
  }
  // No stage after the march stretches an edge far past the base skinning's worst: a spike
  // (this pose's in tracking: the start's worst edge grew with what it carried; sitting, 1.52).
  const double stretchLimit = c.intersectionGuard || c.foldRelaxation
                                  ? c.maxStretch * intersectionGuard_->edges().worst(skinnedOrBase)
                                  : 0.0;
  // Tracking never takes back a vertex held at an own bone's crease: its start was carried
  // through the crease (whose surface turns at half the limb's rate), so taken back it went into
  // the other limb (the arm at 137.5 degrees: 0 pairs the frame before, 289 then).
  std::vector<glm::dvec3> pinned;
  if (tracking && c.intersectionGuard) {
    pinned = base;
    for (size_t w = 0; w < n; ++w)
      if (held[w] && state[w].contactBone >= 0 &&
          ownsBone(binding_, w, static_cast<uint16_t>(state[w].contactBone)))
        pinned[w] = positions_[w];
  }
  if (c.intersectionGuard)
    intersectionGuard_->apply(tracking ? pinned : base, unbulged.empty() ? nullptr : &unbulged,
                              held, c.intersectionHalvings, stretchLimit, positions_, guarded);
  if (c.volumeGuard && c.intersectionGuard) {
    // What the guard took back was first the bulge, and with it the volume: the bulge goes out
    // again from the contacts with the vertices the guard moved held too, so it grows where skin
    // does not cross, and the guard takes back only what this second bulge makes cross. (The
    // fold under tracking: volume 0.899 at 165 degrees, 0.993 with it.)
    std::vector<bool> still(n);
    for (size_t w = 0; w < n; ++w)
      still[w] = held[w] || guarded[w];
    const std::vector<glm::dvec3> guardedPositions = positions_;
    volumeGuard_->bulge(skinnedOrBase, still, c.volumeBulgeRings, positions_);
    std::vector<bool> again(n);
    intersectionGuard_->apply(guardedPositions, nullptr, held, c.intersectionHalvings, stretchLimit,
                              positions_, again);
    for (size_t w = 0; w < n; ++w)
      guarded[w] = guarded[w] || again[w];
  }
  std::vector<bool> repaired(n), pushed(n);
  if (c.intersectionGuard)
    repairSides(binding_, c, stretchLimit, threads_->local.local().eval, *intersectionGuard_, held,
                positions_, guarded, repaired);
  std::vector<TrianglePair> crossing;  // what crosses after the fold relaxation, for the push
  const bool shown = !tracking || tracking->shown;
  const bool push = shown && c.intersectionGuard && c.crossingPushRounds > 0;
  if (c.foldRelaxation && !(tracking && tracking->between))
    foldRelaxation_->apply(skinning, c.foldSpan, c.foldRings, c.foldIterations, c.foldRounds,
                           stretchLimit, positions_, unfolded, push ? &crossing : nullptr);
  if (tracking && tracking->creaseNormals) {
    std::vector<glm::vec3>& normals = *tracking->creaseNormals;
    normals.assign(n, glm::vec3(0.0f));
    forEachWelded(n, threads_->local, [&](size_t w, Threads::Local& local) {
      const State& s = state[w];
      const int home = binding_.home[w];
      if (s.stop != StopReason::Contact || s.contactBone < 0 || home < 0 ||
          !ownsBone(binding_, w, static_cast<uint16_t>(s.contactBone)))
        return;
      const glm::dvec3 across =
          local.eval.boneField(static_cast<size_t>(home), positions_[w]).gradient -
          local.eval.boneField(static_cast<size_t>(s.contactBone), positions_[w]).gradient;
      const double length = glm::length(across);
      if (length > 0.0) normals[w] = glm::vec3(across / length);
    });
  }
  if (tracking && tracking->carried) {
    tracking->carried->resize(rig_.vertexCount());
    for (size_t v = 0; v < tracking->carried->size(); ++v)
      (*tracking->carried)[v] = glm::vec3(positions_[rig_.welding.toWelded[v]]);
  }
  if (push)
    pushCrossingsApart(rest_, binding_, c, skinnedOrBase, stretchLimit, *intersectionGuard_, held,
                       positions_, guarded, pushed, c.foldRelaxation ? &crossing : nullptr);
  std::vector<bool> despiked(n);
  if (shown)
    smoothShown(skinnedOrBase, held, stretchLimit, tracking != nullptr, positions_, guarded,
                despiked);
  contacts_.resize(n);
  for (size_t w = 0; w < n; ++w)
    contacts_[w] = state[w].stop == StopReason::Contact ? state[w].contactBone : int16_t(-1);
  if (!shown) return;
  for (size_t w = 0; w < n; ++w)
    if (positions_[w] != marched[w]) state[w].cached = false;

  // The final residuals, where the smoothing moved a vertex after its last evaluation.
  forEachWelded(n, threads_->local, [&](size_t w, Threads::Local& local) {
    State& s = state[w];
    if (s.cached) return;
    s.f = local.eval.value(positions_[w], binding_.bones[w]);
    s.cached = true;
  });

  // The records are the correction of the base skinning, in either mode: what a tracked frame
  // makes of DQS, not of its start (an internal of the path).
  base_ = tracking ? tracking->skinned : start;
  out.resize(rig_.vertexCount());
  corrections_.resize(rig_.vertexCount());
  for (size_t v = 0; v < out.size(); ++v) {
    const uint32_t w = rig_.welding.toWelded[v];
    const State& s = state[w];
    out[v] = glm::vec3(positions_[w]);
    Correction& r = corrections_[v];
    r.displacement = out[v] - base_[v];
    r.magnitude = glm::length(r.displacement);
    r.iterations = s.iterations;
    r.stop = s.stop;
    r.residual = static_cast<float>(std::abs(s.f - binding_.iso[w]));
    r.confidence = binding_.confidence[w];
    r.contactBone = contacts_[w];
    r.guarded = guarded[w];
    r.unfolded = unfolded[w];
    r.repaired = repaired[w];
    r.pushed = pushed[w];
    r.despiked = despiked[w];
  }
}

}  // namespace isoskin
