#include "isoskin/implicit/skin_binding.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "isoskin/fields/bones.h"

namespace isoskin {
namespace {

double smoothstep(double lo, double hi, double x) {
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Per welded vertex: the bones of its influences of at least `minWeight` (joints without a
// field give their nearest ancestor's bone), sorted, and the bone of a component bound to one
// joint (-1 elsewhere).
void influenceBones(const Rig& rig, const RestMesh& mesh, const GlobalField& field,
                    double minWeight, std::vector<std::vector<uint16_t>>& bones,
                    std::vector<int>& rigidBone) {
  const size_t n = mesh.representative.size();
  bones.assign(n, {});
  std::vector<int> single(n, -1);  // the bone carrying >= 0.999 of the vertex, or -1
  for (size_t w = 0; w < n; ++w) {
    const uint32_t v = mesh.representative[w];
    for (uint32_t k = rig.weights.offsets[v]; k < rig.weights.offsets[v + 1]; ++k) {
      const int bone = field.boneOfJoint(static_cast<int>(rig.weights.joints[k]));
      if (bone < 0) continue;
      if (rig.weights.weights[k] >= minWeight) bones[w].push_back(static_cast<uint16_t>(bone));
      if (rig.weights.weights[k] >= 0.999f) single[w] = bone;
    }
    std::sort(bones[w].begin(), bones[w].end());
    bones[w].erase(std::unique(bones[w].begin(), bones[w].end()), bones[w].end());
  }
  // A component is rigid when all its vertices are carried by the same bone.
  const size_t components = mesh.componentClosed.size();
  std::vector<int> componentBone(components, -2);  // -2: no vertex seen yet
  std::vector<uint32_t> componentOf(n, UINT32_MAX);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      componentOf[mesh.triangles[t][k]] = mesh.triangleComponent[t];
  for (size_t w = 0; w < n; ++w) {
    if (componentOf[w] == UINT32_MAX) continue;
    int& c = componentBone[componentOf[w]];
    c = c == -2 ? single[w] : (c == single[w] ? c : -1);
  }
  rigidBone.assign(n, -1);
  for (size_t w = 0; w < n; ++w)
    if (componentOf[w] != UINT32_MAX && componentBone[componentOf[w]] >= 0)
      rigidBone[w] = componentBone[componentOf[w]];
}

}  // namespace

SkinBinding bindSkin(const Rig& rig, const RestMesh& mesh, const GlobalField& field,
                     const CorrectionParams& params) {
  const size_t n = mesh.representative.size();
  SkinBinding b;
  std::vector<int> rigidBone;
  influenceBones(rig, mesh, field, params.influenceWeight, b.bones, rigidBone);
  // Own bones: the influences and their parent and child bones; a rigid component its bone.
  b.rigid.resize(n);
  for (size_t w = 0; w < n; ++w) {
    std::vector<uint16_t>& own = b.bones[w];
    b.rigid[w] = rigidBone[w] >= 0;
    if (rigidBone[w] >= 0) {
      own.assign(1, static_cast<uint16_t>(rigidBone[w]));
      continue;
    }
    const std::vector<uint16_t> influences = own;
    for (size_t bone = 0; bone < field.boneCount(); ++bone)
      for (const uint16_t i : influences)
        if (field.parentBone(bone) == i || field.parentBone(i) == static_cast<int>(bone))
          own.push_back(static_cast<uint16_t>(bone));
    std::sort(own.begin(), own.end());
    own.erase(std::unique(own.begin(), own.end()), own.end());
  }

  GlobalField rest = field;
  rest.setPose({});
  GlobalField::Evaluator eval(rest);
  b.iso.resize(n);
  b.excess.resize(n);
  b.home.resize(n);
  b.lead.resize(n);
  b.confidence.resize(n);
  b.normals.resize(n);
  double largest = 0.0;
  for (size_t bone = 0; bone < field.boneCount(); ++bone)
    largest = std::max(largest, field.fields().bones[bone].info().radius);
  if (!(largest > 0.0)) largest = 0.01 * rig.boundingDiagonal();
  const std::vector<int> dominant = dominantJoints(rig);
  b.radius.assign(n, largest);
  const double cosFull = std::cos(params.confidenceNormalFullDegrees * M_PI / 180.0);
  const double cosZero = std::cos(params.confidenceNormalZeroDegrees * M_PI / 180.0);
  std::vector<uint16_t> candidates;
  for (size_t w = 0; w < n; ++w) {
    const int bone = dominant[w] < 0 ? -1 : field.boneOfJoint(dominant[w]);
    if (bone >= 0) b.radius[w] = field.fields().bones[static_cast<size_t>(bone)].info().radius;
    const glm::dvec3 p(mesh.positions[w]);
    const GlobalSample own = b.bones[w].empty() ? GlobalSample{} : eval.evaluate(p, b.bones[w]);
    b.iso[w] = own.value;
    const double g = glm::length(own.gradient), m = glm::length(mesh.normals[w]);
    if (g > params.flatGradient / b.radius[w])
      b.normals[w] = -own.gradient / g;
    else
      b.normals[w] = m > 0.0 ? glm::normalize(glm::dvec3(mesh.normals[w])) : glm::dvec3(0, 0, 1);
    // Home: the bone that moves the skin most (a field that merely wins at rest, such as a
    // shin's reaching down over the foot, says nothing about where the skin goes).
    b.home[w] = bone >= 0 && ownsBone(b, w, static_cast<uint16_t>(bone)) ? bone : own.bone;
    rest.candidates(p, 0.0, candidates);
    double obstacle = 0.0;
    for (const uint16_t o : candidates)
      if (!ownsBone(b, w, o)) obstacle = std::max(obstacle, eval.boneField(o, p).value);
    b.excess[w] = std::max(0.0, obstacle - own.value);
    const double homeValue = b.home[w] >= 0 ? eval.boneField(b.home[w], p).value : 0.0;
    for (const uint16_t o : b.bones[w])
      b.lead[w].push_back(static_cast<float>(homeValue - eval.boneField(o, p).value));
    // Confidence: the iso value near 1/2, the outward gradient along the mesh normal.
    const double cosAngle =
        g > 0.0 && m > 0.0 ? glm::dot(-own.gradient / g, glm::dvec3(mesh.normals[w]) / m) : -1.0;
    b.confidence[w] =
        static_cast<float>((1.0 - smoothstep(params.confidenceIsoFull, params.confidenceIsoZero,
                                             std::abs(own.value - 0.5))) *
                           smoothstep(cosZero, cosFull, cosAngle));
  }
  // Spread: the trust of a vertex is at most its neighbours' plus 1 / (rings + 1), so it rises
  // from untrusted skin to full over rings + 1 edges (no seam), and it is never raised: a
  // vertex its fields do not explain keeps its base position (averaging gave such vertices a
  // third of their correction: the male's thumb, rest iso 0.79, took 0.4 of a 0.9-unit contact
  // jump and folded).
  const float step = 1.0f / static_cast<float>(params.confidenceRings + 1);
  std::vector<float> next(n);
  for (int round = 0; round <= params.confidenceRings; ++round) {
    for (size_t w = 0; w < n; ++w) {
      float c = b.confidence[w];
      for (uint32_t k = mesh.neighbours.offsets[w]; k < mesh.neighbours.offsets[w + 1]; ++k)
        c = std::min(c, b.confidence[mesh.neighbours.ids[k]] + step);
      next[w] = c;
    }
    b.confidence.swap(next);
  }
  return b;
}

}  // namespace isoskin
