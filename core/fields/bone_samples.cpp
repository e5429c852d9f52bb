#include "isoskin/fields/bone_samples.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "isoskin/fields/poisson_subset.h"
#include "isoskin/rig/rest_mesh.h"

namespace isoskin {
namespace {

glm::dvec3 closestOnSegment(const Bone& bone, const glm::dvec3& p) {
  const glm::dvec3 a(bone.start), b(bone.end);
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Welded rest positions and their normals. Flips the normals (with a warning) when they point
// into the bones on balance: the file's triangles are wound clockwise.
void weldedGeometry(const Rig& rig, const std::vector<int>& dominant,
                    const std::vector<Bone>& bones, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>& normals, std::vector<std::string>& warnings) {
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  positions = mesh->positions;
  normals = mesh->normals;
  std::vector<int> boneOfJoint(rig.joints.size(), -1);
  for (size_t b = 0; b < bones.size(); ++b)
    boneOfJoint[static_cast<size_t>(bones[b].joint)] = static_cast<int>(b);
  double outward = 0.0;
  for (size_t id = 0; id < positions.size(); ++id) {
    const int b = dominant[id] >= 0 ? boneOfJoint[static_cast<size_t>(dominant[id])] : -1;
    if (b < 0) continue;
    const glm::dvec3 p(positions[id]);
    const glm::dvec3 radial = p - closestOnSegment(bones[static_cast<size_t>(b)], p);
    const double len = glm::length(radial);
    if (len > 0.0) outward += glm::dot(glm::dvec3(normals[id]), radial) / len;
  }
  if (outward < 0.0) {
    for (glm::vec3& n : normals)
      n = -n;
    warnings.push_back("the mesh's triangles face inward on balance: sample normals flipped");
  }
}

}  // namespace

std::vector<BoneSamples> selectSamples(const Rig& rig, const SamplingParams& params,
                                       std::vector<std::string>& warnings) {
  const std::vector<int> dominant = dominantJoints(rig);
  std::vector<Bone> bones = computeBones(rig);
  std::vector<glm::vec3> positions, normals;
  weldedGeometry(rig, dominant, bones, positions, normals, warnings);

  // Only joints whose bone gets a field count as the far side of a culled joint.
  std::vector<bool> hasField(rig.joints.size(), false);
  for (const Bone& bone : bones) {
    if (bone.vertices >= kMinBoneVertices) {
      hasField[static_cast<size_t>(bone.joint)] = true;
    } else {
      const bool one = bone.vertices == 1;
      warnings.push_back("bone '" + rig.joints[static_cast<size_t>(bone.joint)].name +
                         "' dominates only " + std::to_string(bone.vertices) +
                         (one ? " vertex: it gets no field; that vertex is"
                              : " vertices: it gets no field; they are") +
                         " corrected by the other fields");
    }
  }
  std::vector<std::vector<uint32_t>> members(rig.joints.size());
  for (size_t id = 0; id < dominant.size(); ++id)
    if (dominant[id] >= 0) members[static_cast<size_t>(dominant[id])].push_back(uint32_t(id));

  std::vector<BoneSamples> result;
  for (const Bone& bone : bones) {
    const size_t j = static_cast<size_t>(bone.joint);
    if (!hasField[j]) continue;
    const std::string& name = rig.joints[j].name;
    const int parent = rig.joints[j].parent;
    // An end is culled only where another field's bone meets this one.
    const bool cullStart = parent >= 0 && hasField[static_cast<size_t>(parent)];
    const bool cullEnd = bone.child >= 0 && hasField[static_cast<size_t>(bone.child)];
    const double h = params.h;

    BoneSamples s;
    s.bone = bone;
    s.vertices = members[j];
    std::vector<uint32_t> kept;
    double tMin = 1.0, tMax = 0.0;
    for (uint32_t id : s.vertices) {
      if (glm::length(normals[id]) == 0.0f) continue;  // in no triangle: no normal to fit
      const double t = boneParameter(bone, positions[id]);
      tMin = std::min(tMin, t);
      tMax = std::max(tMax, t);
      const bool keep = (!cullStart || t > h) && (!cullEnd || t < 1.0 - h);
      (keep ? kept : s.culled).push_back(id);
    }
    if (kept.size() < static_cast<size_t>(params.minSamples)) {
      warnings.push_back("bone '" + name + "': culling with h = " + std::to_string(h) + " keeps " +
                         std::to_string(kept.size()) + " of " + std::to_string(s.vertices.size()) +
                         " vertices; all are used instead");
      kept.insert(kept.end(), s.culled.begin(), s.culled.end());
      std::sort(kept.begin(), kept.end());
      s.culled.clear();
      s.cullingSkipped = true;
    }
    if (kept.empty()) continue;  // cannot happen with kMinBoneVertices > 0 unless no triangles

    if (params.mode == SamplingMode::Poisson) {
      std::vector<glm::dvec3> candidates;
      candidates.reserve(kept.size());
      for (uint32_t id : kept)
        candidates.emplace_back(positions[id]);
      for (size_t k : poissonDiskSubset(candidates, static_cast<size_t>(params.perBone)))
        s.centres.push_back(kept[k]);
    } else {
      s.centres = kept;
      if (kept.size() > static_cast<size_t>(params.warnAbove))
        warnings.push_back("bone '" + name + "': " + std::to_string(kept.size()) +
                           " centres in 'all' mode (the fit is O(n^3) in time, O(n^2) in "
                           "memory); 'poisson' is much faster");
    }
    for (uint32_t id : s.centres) {
      s.points.emplace_back(positions[id]);
      s.normals.emplace_back(normals[id]);
      s.farthest = std::max(
          s.farthest, glm::distance(s.points.back(), closestOnSegment(bone, s.points.back())));
    }
    if (params.endCaps) {
      // A cap on the axis where the bone's own vertices end (never past the joint nor inside
      // the kept slab), moved capOffset x farthest further out along the axis.
      const glm::dvec3 a(bone.start), axis = glm::dvec3(bone.end) - a;
      const glm::dvec3 dir = glm::normalize(axis);
      const double out = params.capOffset * s.farthest;
      if (cullStart) {
        s.points.push_back(a + std::clamp(tMin, 0.0, h) * axis - out * dir);
        s.normals.push_back(-dir);
      }
      if (cullEnd) {
        s.points.push_back(a + std::clamp(tMax, 1.0 - h, 1.0) * axis + out * dir);
        s.normals.push_back(dir);
      }
      s.endCaps = s.points.size() - s.centres.size();
    }
    result.push_back(std::move(s));
  }
  return result;
}

}  // namespace isoskin
