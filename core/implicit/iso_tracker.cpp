#include "isoskin/implicit/iso_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "isoskin/base/error.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/implicit/new_crossings.h"
#include "isoskin/rig/pose_interpolation.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
namespace {

/// FNV-1a over the bytes of every local transform, continuing from `h`.
uint64_t hashPose(uint64_t h, const Pose& pose) {
  auto mix = [&h](const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      h ^= bytes[i];
      h *= 1099511628211ull;
    }
  };
  const uint64_t n = pose.local.size();
  mix(&n, sizeof n);
  for (const Transform& t : pose.local) {
    mix(&t.translation, sizeof t.translation);
    mix(&t.rotation, sizeof t.rotation);
    mix(&t.scale, sizeof t.scale);
  }
  return h;
}

constexpr uint64_t kHashSeed = 14695981039346656037ull;

/// Whether the poses' local transforms are the same bytes (what hashPose reads).
bool samePose(const Pose& a, const Pose& b) {
  if (a.local.size() != b.local.size()) return false;
  for (size_t i = 0; i < a.local.size(); ++i) {
    const Transform &s = a.local[i], &t = b.local[i];
    if (std::memcmp(&s.translation, &t.translation, sizeof s.translation) != 0 ||
        std::memcmp(&s.rotation, &t.rotation, sizeof s.rotation) != 0 ||
        std::memcmp(&s.scale, &t.scale, sizeof s.scale) != 0)
      return false;
  }
  return true;
}

/// Cosine of half the angle of the rotation between two unit quaternions, in [0, 1].
double cosineBetween(const glm::quat& a, const glm::quat& b) {
  return std::min(1.0, std::abs(static_cast<double>(glm::dot(a, b))));
}

}  // namespace

IsoTracker::IsoTracker(const Rig& rig, ImplicitDeformer& deformer)
    : rig_(rig),
      deformer_(deformer),
      mesh_(restMeshOf(rig)),
      crossings_(deformer.params().tracking.maxSplits > 0 ? std::make_unique<NewCrossings>(*mesh_)
                                                          : nullptr) {
  const SkinBinding& binding = deformer_.binding();
  const BakedFields& fields = deformer_.fields();
  ownJoints_.resize(binding.size());
  homeJoint_.assign(binding.size(), -1);
  for (size_t w = 0; w < binding.size(); ++w) {
    for (const uint16_t b : binding.bones[w])
      ownJoints_[w].push_back(fields.bones[b].info().joint);
    if (binding.home[w] >= 0)
      homeJoint_[w] = fields.bones[static_cast<size_t>(binding.home[w])].info().joint;
  }
  for (const BoneField& bone : fields.bones)
    boneJoint_.push_back(bone.info().joint);
}

IsoTracker::~IsoTracker() = default;

TrackingState IsoTracker::bindState() const {
  TrackingState s;
  s.pose = bindPose(rig_);
  s.positions = rig_.restPositions;
  s.shown = rig_.restPositions;
  s.contacts.assign(deformer_.representatives().size(), -1);
  s.creaseNormals.assign(s.contacts.size(), glm::vec3(0.0f));
  return s;
}

bool IsoTracker::carryCrosses(const TrackingState& state, const std::vector<glm::vec3>& start,
                              const std::vector<glm::vec3>& skinned) {
  const std::vector<uint32_t>& file = mesh_->representative;
  // Both triangles of a pair that counts have a corner in contact (pressedInto below).
  std::vector<uint32_t> tested;
  for (uint32_t t = 0; t < mesh_->triangles.size(); ++t) {
    const glm::uvec3& c = mesh_->triangles[t];
    if (state.contacts[c.x] >= 0 || state.contacts[c.y] >= 0 || state.contacts[c.z] >= 0)
      tested.push_back(t);
  }
  const size_t inContact = tested.size();
  if (inContact == 0) return false;
  std::vector<glm::vec3> now(file.size());
  for (size_t w = 0; w < file.size(); ++w)
    now[w] = start[file[w]];
  auto crossesAt = [&](const std::vector<glm::vec3>& x, const glm::uvec3& a, const glm::uvec3& b) {
    return trianglesIntersect(x[file[a.x]], x[file[a.y]], x[file[a.z]], x[file[b.x]], x[file[b.y]],
                              x[file[b.z]]);
  };
  // Only two sheets pressed into each other (a corner of each was in contact with the other's
  // home bone), over tracking.split_share of the skin in contact: a limb folding onto another.
  // Skin in contact crossing other skin is common on characters, and the correction parts it
  // (split on it, a character's clip took up to 3 times as long).
  const std::vector<int>& home = deformer_.binding().home;
  auto pressedInto = [&](const glm::uvec3& a, const glm::uvec3& b) {
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        if (state.contacts[a[i]] >= 0 && state.contacts[a[i]] == home[b[k]]) return true;
    return false;
  };
  std::vector<bool> crossing(mesh_->triangles.size());
  size_t crossed = 0;
  for (const TrianglePair& p : crossings_->findAmong(now, tested)) {
    const glm::uvec3& a = mesh_->triangles[p.first];
    const glm::uvec3& b = mesh_->triangles[p.second];
    if (!pressedInto(a, b) || !pressedInto(b, a) || crossesAt(state.positions, a, b) ||
        crossesAt(skinned, a, b))
      continue;
    for (const uint32_t t : {p.first, p.second})
      if (!crossing[t]) {
        crossing[t] = true;
        ++crossed;
      }
  }
  return crossed > 0 && static_cast<double>(crossed) >=
                            deformer_.params().tracking.splitShare * static_cast<double>(inContact);
}

void IsoTracker::step(TrackingState& state, const Pose& pose, int splits, bool shown,
                      bool between) {
  const ImplicitSkinningParams& params = deformer_.params();
  // Along a clip, the pose this step starts from is the last step's end: its transforms are kept
  // (one of the two skinnings a step makes besides the correction's).
  std::vector<glm::mat4> before;
  std::vector<BlendedTransform> from, to;
  if (!lastFrom_.empty() && samePose(lastPose_, state.pose)) {
    before.swap(lastBefore_);
    from.swap(lastFrom_);
  } else {
    before = skinningMatrices(rig_, state.pose);
    dqsTransforms(rig_, before, from);
  }
  std::vector<glm::mat4> after = skinningMatrices(rig_, pose);
  dqsTransforms(rig_, after, to);
  lastFrom_.clear();
  // This pose's base skinning: the stateless start, and what the correction refers to.
  std::vector<glm::vec3> skinned(rig_.vertexCount());
  if (params.correction.base == BaseMethod::Lbs)
    skinLbs(rig_, after, skinned);
  else
    for (size_t v = 0; v < skinned.size(); ++v)
      skinned[v] = to[v].apply(rig_.restPositions[v]);  // skinDqs, without blending again

  // Per welded vertex: how far its own bones have turned against each other since the bind
  // pose, and from that the share of the tracked start.
  std::vector<glm::quat> rotation(after.size());
  for (size_t j = 0; j < after.size(); ++j)
    rotation[j] = Transform::fromMatrix(after[j]).rotation;
  const double full = glm::radians(params.tracking.restBlendDegrees);
  std::vector<float> tracked(ownJoints_.size(), 1.0f);
  if (full > 0.0)
    for (size_t w = 0; w < ownJoints_.size(); ++w) {
      const std::vector<int>& joints = ownJoints_[w];
      // The largest angle is that of the smallest |dot|: one acos per vertex.
      double cosine = 1.0;
      for (size_t a = 0; a < joints.size(); ++a)
        for (size_t b = a + 1; b < joints.size(); ++b)
          cosine = std::min(cosine, cosineBetween(rotation[static_cast<size_t>(joints[a])],
                                                  rotation[static_cast<size_t>(joints[b])]));
      const double t = std::min(1.0, 2.0 * std::acos(cosine) / full);
      tracked[w] = static_cast<float>(t * t * (3.0 - 2.0 * t));
    }

  // Skin in contact moves with its home bone: per joint, the change of its skinning matrix.
  std::vector<glm::mat4> moved;
  if (params.tracking.rigidContacts) {
    moved.resize(after.size());
    for (size_t j = 0; j < after.size(); ++j)
      moved[j] = after[j] * glm::inverse(before[j]);
  }
  std::vector<glm::vec3> start(rig_.vertexCount());
  for (size_t v = 0; v < start.size(); ++v) {
    const glm::vec3& base = skinned[v];
    const size_t w = rig_.welding.toWelded[v];
    const float s = tracked[w];
    if (s == 0.0f) {
      start[v] = base;  // exactly the stateless start: the bind pose gives the rest shape
      continue;
    }
    const int home = homeJoint_[w];
    const glm::vec3& p = state.positions[v];
    glm::vec3 carried;
    if (!moved.empty() && state.contacts[w] >= 0 && home >= 0) {
      carried = glm::vec3(moved[static_cast<size_t>(home)] * glm::vec4(p, 1.0f));
      // Across a crease, with the crease: where two fields meet, the surface f_home = f_other
      // moves along its normal by the mean of its two bones' motions (to first order, for
      // fields of equal slope), so a joint's crease turns at half the joint's rate. Carried by
      // its home bone alone, the skin of the limb that turns went across the crease by the
      // whole turn (the arm's fold at 165 degrees: 249 pairs left after the correction). Only a
      // closing crease pushes, one that opens leaves the skin with its bone (the fold at 165
      // degrees: 139 pairs, 187 pushed both ways); and only as far as the fields are trusted
      // there, the normal being theirs (Man_SwordSlash's thumb, trusted at 0.1 to 0.5, drifted
      // up to 0.9 from DQS and stayed crossed: 20.4 pairs a frame against 6.8).
      const glm::vec3 across =
          state.creaseNormals.empty() ? glm::vec3(0.0f) : state.creaseNormals[w];
      const int other = boneJoint_[static_cast<size_t>(state.contacts[w])];
      if (across != glm::vec3(0.0f) && other >= 0) {
        const glm::vec3 byOther(moved[static_cast<size_t>(other)] * glm::vec4(p, 1.0f));
        const float closing = std::max(0.0f, glm::dot(across, byOther - carried));
        carried += 0.5f * deformer_.binding().confidence[w] * closing * across;
      }
    } else {
      carried = to[v].apply(from[v].applyInverse(p));
    }
    start[v] = s == 1.0f ? carried : glm::mix(base, carried, s);
  }
  // Skin in contact that the carry makes cross went too far in one step for the correction to
  // part it (the correction keeps what the start crosses): the arm's fold in 2.5-degree steps
  // crossed from 142.5 degrees on, where in 1.25-degree steps it was clean to 147.5.
  if (splits > 0 && crossings_ && carryCrosses(state, start, skinned)) {
    const Pose half = interpolatePose(state.pose, pose, 0.5);
    step(state, half, splits - 1, false, true);
    step(state, pose, splits - 1, shown, between);
    return;
  }
  const bool crease = params.tracking.rigidContacts && params.tracking.creaseCarry;
  TrackingStep tracking{state.contacts, skinned, &state.positions, &tracked};
  tracking.creaseNormals = crease ? &state.creaseNormals : nullptr;
  tracking.shown = shown;
  tracking.between = between;
  deformer_.correct(after, start, state.shown, &tracking);
  state.contacts = deformer_.lastContacts();
  state.pose = pose;
  lastPose_ = pose;
  lastBefore_.swap(after);
  lastFrom_.swap(to);
}

void IsoTracker::track(TrackingState& state, const Pose& pose, Progress& progress) {
  trackTo(state, pose, progress, true, deformer_.params().tracking.maxStepDegrees);
}

void IsoTracker::trackTo(TrackingState& state, const Pose& pose, Progress& progress, bool shown,
                         double maxStepDegrees, int percentFrom, int percentTo) {
  const double turn = largestTurnDegrees(state.pose, pose);
  const int steps = std::max(1, static_cast<int>(std::ceil(turn / maxStepDegrees)));
  const Pose from = state.pose;
  for (int i = 1; i <= steps; ++i) {
    const int percent =
        percentFrom < 0 ? -1 : percentFrom + (percentTo - percentFrom) * (i - 1) / steps;
    if (progress.wasInterrupted(percent)) throw Cancelled();
    step(state, i == steps ? pose : interpolatePose(from, pose, double(i) / steps),
         deformer_.params().tracking.maxSplits, shown && i == steps, i < steps);
  }
}

void IsoTracker::deform(const Pose& pose, std::vector<glm::vec3>& out, Progress& progress) {
  TrackingState state = bindState();
  trackTo(state, pose, progress, true, deformer_.params().tracking.bindStepDegrees, 0, 100);
  out = std::move(state.shown);
}

void IsoTracker::hashSequence(const PoseAtFrame& poseAt, int last, Progress& progress,
                              std::vector<uint64_t>& keys) {
  keys.resize(static_cast<size_t>(std::max(last, -1) + 1));
  uint64_t h = kHashSeed;
  for (size_t f = 0; f < keys.size(); ++f) {
    // A frame far into a sequence takes long to hash alone: a stop is heard on the way.
    if (f % 4096 == 4095 && progress.wasInterrupted(-1)) throw Cancelled();
    keys[f] = h = hashPose(h, poseAt(static_cast<int>(f)));
  }
}

void IsoTracker::deformFrame(int frame, const PoseAtFrame& poseAt, std::vector<glm::vec3>& out,
                             Progress& progress) {
  if (frame < 0) return deform(poseAt(frame), out, progress);
  std::vector<uint64_t> keys;
  hashSequence(poseAt, frame, progress, keys);
  deformAt(frame, poseAt, keys, out, progress);
}

void IsoTracker::deformFrames(const std::vector<int>& frames, const PoseAtFrame& poseAt,
                              const Deformer::FrameVisitor& visit, Progress& progress) {
  // The percentages are the caller's (of its frames): here `progress` only asks for stops.
  struct StopsOnly : Progress {
    explicit StopsOnly(Progress& p) : caller(p) {}
    bool wasInterrupted(int) override { return caller.wasInterrupted(-1); }
    Progress& caller;
  } stops(progress);
  std::vector<uint64_t> keys;
  hashSequence(poseAt, frames.empty() ? -1 : *std::max_element(frames.begin(), frames.end()), stops,
               keys);
  std::vector<glm::vec3> out;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i] < 0)
      deform(poseAt(frames[i]), out, stops);
    else
      deformAt(frames[i], poseAt, keys, out, stops);
    visit(i, out);
  }
}

void IsoTracker::deformAt(int frame, const PoseAtFrame& poseAt, const std::vector<uint64_t>& keys,
                          std::vector<glm::vec3>& out, Progress& progress) {
  // States of another sequence are of no use any more.
  for (auto it = cache_.begin(); it != cache_.end() && it->first <= frame;)
    it = it->second.key != keys[static_cast<size_t>(it->first)] ? cache_.erase(it) : std::next(it);
  const auto hit = cache_.find(frame);
  if (hit != cache_.end()) {
    deformer_.corrections_ = hit->second.corrections;
    deformer_.base_ = hit->second.base;
    deformer_.contacts_ = hit->second.lastContacts;
    keepLast(frame);
    out = hit->second.state.shown;
    return;
  }
  // Resume strictly before `frame`, so the deformer's records are this frame's.
  TrackingState state;
  int done = -1;
  const Cached* resumed = nullptr;
  const auto next = cache_.lower_bound(frame);
  if (next != cache_.begin()) {
    const auto it = std::prev(next);
    state = it->second.state;
    done = it->first;
    resumed = &it->second;
  } else {
    state = bindState();
  }
  Pose pose = poseAt(done + 1);
  for (int f = done + 1; f <= frame; ++f) {
    // Its share of the percentage, given before each of its sub-steps (frame 0 from the bind
    // pose may take dozens).
    const int from = static_cast<int>(100LL * (f - done - 1) / (frame - done));
    const int to = static_cast<int>(100LL * (f - done) / (frame - done));
    const bool kept = f % kCheckpointEvery == 0 || f == frame;
    Pose after = f < frame ? poseAt(f + 1) : Pose{};
    if (f > 0 && samePose(state.pose, pose)) {
      // A held pose keeps the skin it was reached with, and its records. Corrected again from
      // its own result, skin that a stage after the march had moved across a contact surface
      // went back onto it, frame after frame (the arm held at 165 degrees: vertices moving by
      // up to 4% of the diagonal every frame; core/implicit/README.md).
      if (progress.wasInterrupted(from)) throw Cancelled();
      if (f == done + 1 && resumed != nullptr) {
        deformer_.corrections_ = resumed->corrections;
        deformer_.base_ = resumed->base;
        deformer_.contacts_ = resumed->lastContacts;
      }
    } else {
      // The frame before a hold is shown: the hold gives back its skin and records.
      const TrackingParams& tracking = deformer_.params().tracking;
      trackTo(state, pose, progress, kept || (f < frame && samePose(pose, after)),
              f == 0 ? tracking.bindStepDegrees : tracking.maxStepDegrees, from, to);
    }
    pose = std::move(after);
    if (kept)
      cache_[f] = Cached{keys[static_cast<size_t>(f)], state, deformer_.corrections_,
                         deformer_.base_, deformer_.contacts_};
  }
  keepLast(frame);
  out = state.shown;
}

void IsoTracker::keepLast(int frame) {
  if (lastFrame_ >= 0 && lastFrame_ != frame && lastFrame_ % kCheckpointEvery != 0)
    cache_.erase(lastFrame_);
  lastFrame_ = frame;
}

}  // namespace isoskin
