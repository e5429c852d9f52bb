#include "isoskin/implicit/global_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "isoskin/base/error.h"
#include "isoskin/implicit/field_composition.h"

namespace isoskin {

GlobalField::GlobalField(const Rig& rig, const BakedFields& fields, const CompositionParams& params)
    : fields_(fields), params_(params), controller_(params) {
  const size_t n = fields.bones.size();
  if (n > std::numeric_limits<uint16_t>::max())
    throw InputError(rig.name, "too many bones with fields (at most 65535)");
  std::vector<int> boneOf(rig.joints.size(), -1);
  for (size_t b = 0; b < n; ++b) {
    const int j = fields.bones[b].info().joint;
    if (j < 0 || static_cast<size_t>(j) >= rig.joints.size())
      throw InputError(rig.name, "field '" + fields.bones[b].info().bone +
                                     "' names a joint the rig does not have");
    boneOf[static_cast<size_t>(j)] = static_cast<int>(b);
  }
  // Joints come parents first, so each joint's nearest ancestor bone is known before it.
  jointBone_.assign(rig.joints.size(), -1);
  std::vector<int> ancestorBone(rig.joints.size(), -1);  // nearest strict ancestor with a field
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    const int parent = rig.joints[j].parent;
    ancestorBone[j] = parent < 0 ? -1 : jointBone_[static_cast<size_t>(parent)];
    jointBone_[j] = boneOf[j] >= 0 ? boneOf[j] : ancestorBone[j];
  }
  // The grids' index maps, from one sampler per bone (they are the same for every sampler).
  for (const BoneField& bone : fields.bones) {
    FieldSampler sampler(bone);
    modelToIndex_.push_back(sampler.modelToIndex());
    indexBox_.emplace_back(sampler.indexBoxMin(), sampler.indexBoxMax());
  }
  parent_.assign(n, -1);
  operators_.assign(n, params.jointOperator);
  for (size_t b = 0; b < n; ++b)
    parent_[b] = ancestorBone[static_cast<size_t>(fields.bones[b].info().joint)];
  setPose({});
}

void GlobalField::setJointOperator(const Rig& rig, const std::string& joint,
                                   CompositionOperator op) {
  const int j = rig.findJoint(joint);
  if (j < 0) throw InputError(joint, "no joint of that name");
  for (size_t b = 0; b < fields_.bones.size(); ++b)
    if (fields_.bones[b].info().joint == j) operators_[b] = op;
}

void GlobalField::setPose(const std::vector<glm::mat4>& skinning) {
  posed_.resize(fields_.bones.size());
  for (size_t b = 0; b < fields_.bones.size(); ++b) {
    const BoneFieldInfo& info = fields_.bones[b].info();
    const glm::dmat4 s =
        skinning.empty() ? glm::dmat4(1.0) : glm::dmat4(skinning[static_cast<size_t>(info.joint)]);
    PosedBone& pb = posed_[b];
    pb.toRest = glm::inverse(s);
    pb.gradientMap = glm::transpose(glm::dmat3(pb.toRest));
    // The posed box: the 8 corners of the bone-local support box, to the posed model frame.
    const glm::dmat4 toPosed = s * info.restFrame;
    pb.toIndex = modelToIndex_[b] * pb.toRest;
    // |toIndex d| <= |toIndex|_F |d|: the Frobenius norm bounds the largest singular value.
    const glm::dmat3 m(pb.toIndex);
    pb.indexScale = std::sqrt(glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2]));
    pb.indexMin = indexBox_[b].first;
    pb.indexMax = indexBox_[b].second;
    pb.boxMin = glm::dvec3(std::numeric_limits<double>::max());
    pb.boxMax = -pb.boxMin;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 local((c & 1) ? info.boxMax.x : info.boxMin.x,
                             (c & 2) ? info.boxMax.y : info.boxMin.y,
                             (c & 4) ? info.boxMax.z : info.boxMin.z);
      const glm::dvec3 p(toPosed * glm::dvec4(local, 1.0));
      pb.boxMin = glm::min(pb.boxMin, p);
      pb.boxMax = glm::max(pb.boxMax, p);
    }
  }
}

void GlobalField::candidates(const glm::dvec3& p, double margin, std::vector<uint16_t>& out) const {
  out.clear();
  // The box grown by margin holds p when p + margin >= min and p - margin <= max.
  const glm::dvec3 up = p + glm::dvec3(margin), down = p - glm::dvec3(margin);
  for (size_t b = 0; b < posed_.size(); ++b) {
    const PosedBone& pb = posed_[b];
    if (!(up.x >= pb.boxMin.x && up.y >= pb.boxMin.y && up.z >= pb.boxMin.z &&
          down.x <= pb.boxMax.x && down.y <= pb.boxMax.y && down.z <= pb.boxMax.z))
      continue;
    // The oriented box in index space, grown by the margin's largest length there.
    const glm::dvec3 ijk(pb.toIndex * glm::dvec4(p, 1.0));
    const glm::dvec3 grow(margin * pb.indexScale);
    if (glm::all(glm::greaterThanEqual(ijk + grow, pb.indexMin)) &&
        glm::all(glm::lessThanEqual(ijk - grow, pb.indexMax)))
      out.push_back(static_cast<uint16_t>(b));
  }
}

GlobalField::Evaluator::Evaluator(const GlobalField& field) : field_(field) {
  samplers_.reserve(field.boneCount());
  for (size_t b = 0; b < field.boneCount(); ++b) {
    samplers_.emplace_back(field.fields_.bones[b]);
    all_.push_back(static_cast<uint16_t>(b));
  }
}

FieldSample GlobalField::Evaluator::boneField(size_t bone, const glm::dvec3& p) {
  const PosedBone& pb = field_.posed_[bone];
  FieldSample s = samplers_[bone].sampleIndex(glm::dvec3(pb.toIndex * glm::dvec4(p, 1.0)));
  s.gradient = pb.gradientMap * s.gradient;
  return s;
}

double GlobalField::Evaluator::boneValue(size_t bone, const glm::dvec3& p) {
  const PosedBone& pb = field_.posed_[bone];
  return samplers_[bone].sampleValueIndex(glm::dvec3(pb.toIndex * glm::dvec4(p, 1.0)));
}

GlobalSample GlobalField::Evaluator::evaluate(const glm::dvec3& p) {
  return evaluate(p, all_);
}

const FieldSample& GlobalField::Evaluator::withGradient(Hit& h) {
  if (!h.hasGradient) {
    h.sample.gradient =
        field_.posed_[h.bone].gradientMap * samplers_[h.bone].sampleGradientIndex(h.ijk);
    h.hasGradient = true;
  }
  return h.sample;
}

GlobalSample GlobalField::Evaluator::evaluate(const glm::dvec3& p,
                                              const std::vector<uint16_t>& bones) {
  return compose(p, bones, true);
}

double GlobalField::Evaluator::value(const glm::dvec3& p, const std::vector<uint16_t>& bones) {
  return compose(p, bones, false).value;
}

double GlobalField::Evaluator::value(const glm::dvec3& p) {
  return value(p, all_);
}

GlobalSample GlobalField::Evaluator::compose(const glm::dvec3& p,
                                             const std::vector<uint16_t>& bones,
                                             bool wantGradient) {
  // Values first; gradients only for the fields that can win (the largest single field, and
  // the pairs whose value can exceed the best so far), so most lookups read one grid, not two.
  hits_.clear();
  double best = 0.0;
  int bestHit = -1;
  for (const uint16_t b : bones) {
    const PosedBone& pb = field_.posed_[b];
    if (p.x < pb.boxMin.x || p.y < pb.boxMin.y || p.z < pb.boxMin.z || p.x > pb.boxMax.x ||
        p.y > pb.boxMax.y || p.z > pb.boxMax.z)
      continue;
    const glm::dvec3 ijk(pb.toIndex * glm::dvec4(p, 1.0));
    if (ijk.x < pb.indexMin.x || ijk.y < pb.indexMin.y || ijk.z < pb.indexMin.z ||
        ijk.x > pb.indexMax.x || ijk.y > pb.indexMax.y || ijk.z > pb.indexMax.z)
      continue;  // outside the (oriented) support box
    const double value = samplers_[b].sampleValueIndex(ijk);
    if (!(value > 0.0)) continue;  // outside this field: no contribution to max or pairs
    if (value > best) {
      best = value;
      bestHit = static_cast<int>(hits_.size());
    }
    hits_.push_back({b, ijk, FieldSample{value, glm::dvec3(0.0)}, false});
  }
  GlobalSample out;
  if (bestHit < 0) return out;
  out.value = best;
  out.bone = hits_[static_cast<size_t>(bestHit)].bone;
  bool bestIsPair = false;
  // Pairs: each bone with its parent bone, when both are non-zero here. The blend adds at most
  // max(width / 4, bulge height) P to max(f1, f2): a pair below the best even with that is
  // skipped without its gradients.
  const double reach = std::max(field_.params_.blendWidth / 4.0,
                                field_.params_.bulge ? field_.params_.bulgeHeight : 0.0);
  for (Hit& h : hits_) {
    const int parent = field_.parent_[h.bone];
    if (parent < 0 || field_.operators_[h.bone] == CompositionOperator::Max) continue;
    for (Hit& q : hits_) {
      if (q.bone != parent) continue;
      const double f1 = h.sample.value, f2 = q.sample.value;
      const double bound = std::max(f1, f2) + reach * 16.0 * f1 * (1.0 - f1) * f2 * (1.0 - f2);
      if (bound > out.value) {
        const FieldSample& a = withGradient(h);
        const FieldSample& c = withGradient(q);
        const FieldSample g =
            composeBlendAt(a, c, field_.controller_(a.gradient, c.gradient), field_.params_);
        if (g.value > out.value) {
          out.value = g.value;
          out.gradient = g.gradient;
          out.bone = f1 >= f2 ? h.bone : q.bone;
          bestIsPair = true;
        }
      }
      break;
    }
  }
  if (!bestIsPair && wantGradient)
    out.gradient = withGradient(hits_[static_cast<size_t>(bestHit)]).gradient;
  return out;
}

std::vector<double> restIsoValues(const GlobalField& field,
                                  const std::vector<glm::dvec3>& restPoints) {
  GlobalField rest = field;  // a copy posed at rest, so `field` keeps its pose
  rest.setPose({});
  std::vector<double> iso(restPoints.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, restPoints.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      GlobalField::Evaluator eval(rest);
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        iso[i] = eval.value(restPoints[i]);
                    });
  return iso;
}

}  // namespace isoskin
