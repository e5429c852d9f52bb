#include "isoskin/implicit/arap_target.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace isoskin {

glm::dvec3 arapOffset(const OneRingWeights& rings, size_t v, const std::vector<glm::dvec3>& rest,
                      const std::vector<glm::dvec3>& posed) {
  const uint32_t begin = rings.offsets[v], end = rings.offsets[v + 1];
  if (begin == end) return glm::dvec3(0.0);
  const glm::dvec3 r = rest[v], p = posed[v];
  // Covariance S = sum_j |w_j| e_j e'_j^T, rest edges e_j, posed edges e'_j.
  glm::dmat3 cov(0.0);
  for (uint32_t k = begin; k < end; ++k)
    cov += std::abs(rings.weights[k]) *
           glm::outerProduct(rest[rings.ids[k]] - r, posed[rings.ids[k]] - p);
  const glm::dmat3 rot = bestRotation(cov);
  glm::dvec3 offset(0.0);
  for (uint32_t k = begin; k < end; ++k)
    offset += rings.weights[k] * (posed[rings.ids[k]] + rot * (r - rest[rings.ids[k]]) - p);
  return offset;
}

glm::dmat3 bestRotation(const glm::dmat3& covariance) {
  // glm is column-major: covariance[c][r] is row r, column c.
  Eigen::Matrix3d s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      s(r, c) = covariance[c][r];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(s, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (!(svd.singularValues()(1) > 1e-12 * svd.singularValues()(0))) return glm::dmat3(1.0);
  Eigen::Matrix3d u = svd.matrixU();
  if ((svd.matrixV() * u.transpose()).determinant() < 0.0) u.col(2) *= -1.0;
  const Eigen::Matrix3d rot = svd.matrixV() * u.transpose();
  glm::dmat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out[c][r] = rot(r, c);
  return out;
}

}  // namespace isoskin
