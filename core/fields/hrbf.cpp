#include "isoskin/fields/hrbf.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

constexpr const char* kSource = "HRBF fit";

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// grad phi(v) = 3 |v| v for phi(r) = r^3.
glm::dvec3 gradPhi(const glm::dvec3& v, double r) {
  return 3.0 * r * v;
}

// Fills the (4m + 4)^2 interpolation matrix (paper Eqs. 4-5, in our "+ beta" sign). Unknowns per
// centre k: alpha_k at 4k, beta_k at 4k+1..4k+3; then a at 4m..4m+2 and b at 4m+3. Rows per
// centre j: the value constraint at 4j, the gradient constraint at 4j+1..4j+3; then the side
// conditions sum alpha_k c_k - beta_k = 0 (4m..4m+2) and sum alpha_k = 0 (4m+3).
Eigen::MatrixXd buildSystem(const std::vector<glm::dvec3>& c) {
  const Eigen::Index m = static_cast<Eigen::Index>(c.size());
  const Eigen::Index n = 4 * m + 4;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index k = 0; k < m; ++k) {
      const glm::dvec3 v = c[static_cast<size_t>(j)] - c[static_cast<size_t>(k)];
      const double r = glm::length(v);
      const glm::dvec3 g = gradPhi(v, r);
      A(4 * j, 4 * k) = r * r * r;
      for (int i = 0; i < 3; ++i) {
        A(4 * j, 4 * k + 1 + i) = g[i];
        A(4 * j + 1 + i, 4 * k) = g[i];
        // Hessian entries 3 (r delta_il + v_i v_l / r).
        for (int l = 0; l < 3; ++l) {
          A(4 * j + 1 + i, 4 * k + 1 + l) =
              r > 0.0 ? 3.0 * ((i == l ? r : 0.0) + v[i] * v[l] / r) : 0.0;
        }
      }
    }
    const glm::dvec3& cj = c[static_cast<size_t>(j)];
    for (int i = 0; i < 3; ++i) {
      A(4 * j, 4 * m + i) = cj[i];         // a . c_j
      A(4 * j + 1 + i, 4 * m + i) = 1.0;   // grad (a . x) = a
      A(4 * m + i, 4 * j) = cj[i];         // sum alpha_k c_k ...
      A(4 * m + i, 4 * j + 1 + i) = -1.0;  // ... - beta_k
    }
    A(4 * j, 4 * m + 3) = 1.0;  // b
    A(4 * m + 3, 4 * j) = 1.0;  // sum alpha_k
  }
  return A;
}

double maxAbsResidual(const Eigen::MatrixXd& A, const Eigen::VectorXd& x,
                      const Eigen::VectorXd& rhs) {
  return (A * x - rhs).cwiseAbs().maxCoeff();
}

}  // namespace

Hrbf Hrbf::fit(const std::vector<glm::dvec3>& centres, const std::vector<glm::dvec3>& normals,
               HrbfFitReport* report) {
  if (centres.empty()) throw InputError(kSource, "no samples");
  if (centres.size() != normals.size()) {
    throw InputError(kSource, std::to_string(centres.size()) + " centres but " +
                                  std::to_string(normals.size()) + " normals");
  }
  const size_t m = centres.size();
  std::vector<glm::dvec3> unitNormals(m);
  glm::dvec3 origin(0.0);
  for (size_t k = 0; k < m; ++k) {
    if (!finite(centres[k])) {
      throw InputError(kSource, "centre " + std::to_string(k) + " is not finite");
    }
    if (!finite(normals[k])) {
      throw InputError(kSource, "normal " + std::to_string(k) + " is not finite");
    }
    const double len = glm::length(normals[k]);
    if (!(len > 1e-300) || !std::isfinite(len)) {
      throw InputError(kSource, "normal " + std::to_string(k) + " has zero or overflowing length");
    }
    unitNormals[k] = normals[k] / len;
    origin += centres[k];
  }
  origin /= static_cast<double>(m);
  double scale = 0.0;
  for (const glm::dvec3& c : centres)
    scale = std::max(scale, glm::length(c - origin));
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;  // one point, or all coincide

  Hrbf h;
  h.origin_ = origin;
  h.scale_ = scale;
  std::vector<glm::dvec3> normalised(m);
  for (size_t k = 0; k < m; ++k)
    normalised[k] = (centres[k] - origin) / scale;

  const Eigen::MatrixXd A = buildSystem(normalised);
  const Eigen::Index n = A.rows();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < m; ++k) {
    for (int i = 0; i < 3; ++i)
      rhs(static_cast<Eigen::Index>(4 * k + 1 + i)) = unitNormals[k][i];
  }

  // Exact solve first. It is accepted when finite, reasonably conditioned and accurate.
  const double aNorm = A.cwiseAbs().maxCoeff();
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  Eigen::VectorXd x = lu.solve(rhs);
  bool ok = x.allFinite() && lu.rcond() > 1e-13;
  if (ok) ok = maxAbsResidual(A, x, rhs) < 1e-8;
  bool regularised = false;
  if (!ok) {
    // Tikhonov-regularised least squares: min |A x - rhs|^2 + mu^2 |x|^2, solved as the stacked
    // system [A; mu I] x = [rhs; 0] by Householder QR (full rank for mu > 0, and better
    // conditioned than the normal equations). mu is relative to the matrix's size.
    const double mu = 1e-6 * std::max(aNorm, 1.0);
    Eigen::MatrixXd S(2 * n, n);
    S.topRows(n) = A;
    S.bottomRows(n) = mu * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd t = Eigen::VectorXd::Zero(2 * n);
    t.head(n) = rhs;
    x = S.householderQr().solve(t);
    if (!x.allFinite()) x.setZero();  // cannot happen for finite S; keeps the no-NaN promise
    regularised = true;
  }

  for (size_t k = 0; k < m; ++k) {
    const Eigen::Index o = static_cast<Eigen::Index>(4 * k);
    h.cx_.push_back(normalised[k].x);
    h.cy_.push_back(normalised[k].y);
    h.cz_.push_back(normalised[k].z);
    h.alpha_.push_back(x(o));
    h.bx_.push_back(x(o + 1));
    h.by_.push_back(x(o + 2));
    h.bz_.push_back(x(o + 3));
  }
  const Eigen::Index p = static_cast<Eigen::Index>(4 * m);
  h.a_ = glm::dvec3(x(p), x(p + 1), x(p + 2));
  h.b_ = x(p + 3);

  if (report) {
    HrbfFitReport r;
    r.regularised = regularised;
    for (size_t k = 0; k < m; ++k) {
      glm::dvec3 g;
      const double d = h.valueAndGradient(centres[k], g);
      r.maxValueResidual = std::max(r.maxValueResidual, std::abs(d));
      const double gl = glm::length(g);
      const double cosA = gl > 0.0 ? std::clamp(glm::dot(g, unitNormals[k]) / gl, -1.0, 1.0) : -1.0;
      r.maxAngleDegrees = std::max(r.maxAngleDegrees, glm::degrees(std::acos(cosA)));
    }
    *report = r;
  }
  return h;
}

double Hrbf::valueAndGradient(const glm::dvec3& x, glm::dvec3& gradient) const {
  // Evaluate in normalised coordinates y = (x - origin) / s: d(x) = s d~(y), grad d = grad d~.
  const glm::dvec3 y = (x - origin_) / scale_;
  const double *cx = cx_.data(), *cy = cy_.data(), *cz = cz_.data();
  const double *alpha = alpha_.data(), *bx = bx_.data(), *by = by_.data(), *bz = bz_.data();
  double d = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
  // With v = y - c_k, r = |v|: alpha phi + beta . grad phi = alpha r^3 + 3 r (beta . v), and
  // alpha grad phi + Hess phi beta = 3 [(alpha r + (beta . v) / r) v + r beta] (the Hessian term
  // vanishes at r = 0). Written per component so the loop vectorises (this is the bake's cost).
#pragma omp simd reduction(+ : d, gx, gy, gz)
  for (size_t k = 0; k < cx_.size(); ++k) {
    const double vx = y.x - cx[k], vy = y.y - cy[k], vz = y.z - cz[k];
    const double r = std::sqrt(vx * vx + vy * vy + vz * vz);
    const double bv = bx[k] * vx + by[k] * vy + bz[k] * vz;
    const double s = alpha[k] * r + (r > 0.0 ? bv / r : 0.0);
    d += r * (alpha[k] * r * r + 3.0 * bv);
    gx += s * vx + r * bx[k];
    gy += s * vy + r * by[k];
    gz += s * vz + r * bz[k];
  }
  gradient = a_ + 3.0 * glm::dvec3(gx, gy, gz);
  return scale_ * (d + glm::dot(a_, y) + b_);
}

double Hrbf::value(const glm::dvec3& x) const {
  glm::dvec3 g;
  return valueAndGradient(x, g);
}

}  // namespace isoskin
