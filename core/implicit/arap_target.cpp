#include "isoskin/implicit/arap_target.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace isoskin {

glm::dvec3 arapOffset(const OneRingWeights& rings, size_t v, const std::vector<glm::dvec3>& rest,
                      const std::vector<glm::dvec3>& posed) {
  const uint32_t begin = rings.offsets[v], end = rings.offsets[v + 1];
  if (begin == end) return glm::dvec3(0.0);
  const glm::dvec3 r = rest[v], p = posed[v];
  // Covariance S = sum_j |w_j| e_j e'_j^T, rest edges e_j, posed edges e'_j; R = V U^T of its
  // SVD U S V^T, a reflection turned into a rotation by flipping the weakest axis.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t k = begin; k < end; ++k) {
    const glm::dvec3 e = rest[rings.ids[k]] - r, q = posed[rings.ids[k]] - p;
    const Eigen::Vector3d a(e.x, e.y, e.z), b(q.x, q.y, q.z);
    cov += std::abs(rings.weights[k]) * a * b.transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  if (svd.singularValues()(1) > 1e-12 * svd.singularValues()(0)) {
    Eigen::Matrix3d u = svd.matrixU();
    if ((svd.matrixV() * u.transpose()).determinant() < 0.0) u.col(2) *= -1.0;
    rot = svd.matrixV() * u.transpose();
  }
  glm::dvec3 offset(0.0);
  for (uint32_t k = begin; k < end; ++k) {
    const glm::dvec3 d = r - rest[rings.ids[k]];
    const Eigen::Vector3d turned = rot * Eigen::Vector3d(d.x, d.y, d.z);
    offset += rings.weights[k] *
              (posed[rings.ids[k]] + glm::dvec3(turned.x(), turned.y(), turned.z()) - p);
  }
  return offset;
}

}  // namespace isoskin
