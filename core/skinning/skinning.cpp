#include "isoskin/skinning/skinning.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace isoskin {
namespace {

constexpr size_t kGrain = 2048;

template <class Body>
void forEachVertexBlock(size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kGrain),
                    [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end()); });
}

/// Rigid part of a skinning matrix as a unit dual quaternion (real q, dual e = t q / 2), and
/// the scale/shear matrix that remains: M = [R S | t].
struct DualJoint {
  glm::quat real;
  glm::quat dual;
  glm::mat3 scaleShear;
};

/// Rotation factor of the polar decomposition A = R S (S symmetric), by Higham's iteration
/// R <- (R + R^-T) / 2. A reflection in A is moved into S by flipping A's first column first.
glm::dmat3 polarRotation(glm::dmat3 a) {
  if (glm::determinant(a) < 0.0) a[0] = -a[0];
  glm::dmat3 r = a;
  for (int it = 0; it < 50; ++it) {
    const glm::dmat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
    double change = 0.0;
    for (int c = 0; c < 3; ++c)
      change = std::max(change, glm::length(next[c] - r[c]));
    r = next;
    if (change < 1e-12) break;
  }
  return r;
}

DualJoint splitSkinningMatrix(const glm::mat4& m) {
  const glm::dmat3 a(m);
  const glm::dmat3 r = polarRotation(a);
  DualJoint dj;
  dj.real = glm::normalize(glm::quat_cast(glm::mat3(r)));
  const glm::vec3 t(m[3]);
  dj.dual = 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * dj.real);
  dj.scaleShear = glm::mat3(glm::transpose(r) * a);
  return dj;
}

bool isIdentity(const glm::mat3& s) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(s[c][r] - (c == r ? 1.0f : 0.0f)) > 1e-5f) return false;
  return true;
}

}  // namespace

void skinLbs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out) {
  const SparseWeights& w = rig.weights;
  out.resize(rig.vertexCount());
  forEachVertexBlock(rig.vertexCount(), [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const glm::vec4 p(rig.restPositions[v], 1.0f);
      glm::vec3 acc(0.0f);
      for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
        acc += w.weights[k] * glm::vec3(skinning[w.joints[k]] * p);
      out[v] = acc;
    }
  });
}

namespace {

/// The joints of skinDqs and dqsTransforms, and whether all are rigid.
bool splitAll(const std::vector<glm::mat4>& skinning, std::vector<DualJoint>& dj) {
  dj.resize(skinning.size());
  bool rigid = true;
  for (size_t j = 0; j < skinning.size(); ++j) {
    dj[j] = splitSkinningMatrix(skinning[j]);
    rigid = rigid && isIdentity(dj[j].scaleShear);
  }
  return rigid;
}

BlendedTransform blendAt(const SparseWeights& w, size_t v, const std::vector<DualJoint>& dj,
                         bool rigid) {
  const uint32_t k0 = w.offsets[v], k1 = w.offsets[v + 1];
  uint32_t pivot = k0;  // the hemisphere of the strongest influence
  for (uint32_t k = k0 + 1; k < k1; ++k)
    if (w.weights[k] > w.weights[pivot]) pivot = k;
  const glm::quat& ref = dj[w.joints[pivot]].real;
  glm::quat b0(0.0f, 0.0f, 0.0f, 0.0f), be(0.0f, 0.0f, 0.0f, 0.0f);
  BlendedTransform t;
  t.rigid = rigid;
  if (!rigid) t.scaleShear = glm::mat3(0.0f);
  for (uint32_t k = k0; k < k1; ++k) {
    const DualJoint& d = dj[w.joints[k]];
    const float wk = glm::dot(d.real, ref) < 0.0f ? -w.weights[k] : w.weights[k];
    b0 += wk * d.real;
    be += wk * d.dual;
    if (!rigid) t.scaleShear += w.weights[k] * d.scaleShear;
  }
  const float norm = glm::length(b0);
  const glm::quat c0 = b0 / norm, ce = be / norm;
  const glm::vec3 r(c0.x, c0.y, c0.z), e(ce.x, ce.y, ce.z);
  t.rotation = c0;
  t.translation = 2.0f * (c0.w * e - ce.w * r + glm::cross(r, e));
  return t;
}

}  // namespace

glm::vec3 BlendedTransform::applyInverse(const glm::vec3& y) const {
  const glm::vec3 x = glm::conjugate(rotation) * (y - translation);
  return rigid ? x : glm::inverse(scaleShear) * x;
}

void dqsTransforms(const Rig& rig, const std::vector<glm::mat4>& skinning,
                   std::vector<BlendedTransform>& out) {
  std::vector<DualJoint> dj;
  const bool rigid = splitAll(skinning, dj);
  out.resize(rig.vertexCount());
  forEachVertexBlock(rig.vertexCount(), [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v)
      out[v] = blendAt(rig.weights, v, dj, rigid);
  });
}

void skinDqs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out) {
  std::vector<DualJoint> dj;
  const bool rigid = splitAll(skinning, dj);
  out.resize(rig.vertexCount());
  forEachVertexBlock(rig.vertexCount(), [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v)
      out[v] = blendAt(rig.weights, v, dj, rigid).apply(rig.restPositions[v]);
  });
}

}  // namespace isoskin
