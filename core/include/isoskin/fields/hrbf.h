#pragma once
// Hermite radial basis function implicit (Macêdo, Gois, Velho, "Hermite Radial Basis Function
// Implicits", CGF 30(1), 2011; DESIGN.md "HRBF fit"). One per bone, fitted to samples (points on
// the skin with unit outward normals) given in the bone's rest frame, in model units.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// What the fit achieved at its own centres.
struct HrbfFitReport {
  double maxValueResidual = 0.0;  ///< max_k |d(c_k)|, model units.
  double maxAngleDegrees = 0.0;   ///< max_k angle(grad d(c_k), n_k), degrees.
  bool regularised = false;       ///< true when the Tikhonov least-squares fallback was used.
};

/// d(x) = sum_k [ alpha_k phi(|x - c_k|) + beta_k . grad phi(|x - c_k|) ] + a . x + b, with
/// phi(r) = r^3, so grad phi(v) = 3 |v| v and Hess phi(v) = 3 (|v| I + v v^T / |v|) (zero at
/// v = 0). Sign convention: "+ beta" as DESIGN.md writes it (the paper writes "- beta"; the two
/// differ only by the sign of beta). Interpolation (paper Eq. 4): d(c_k) = 0 and
/// grad d(c_k) = n_k; side conditions for the degree-1 polynomial (paper Eq. 5, in our sign):
/// sum_k alpha_k = 0 and sum_k (alpha_k c_k - beta_k) = 0. Hence d < 0 inside, > 0 outside, and
/// near the samples d approximates a signed distance (|grad d| ~ 1).
///
/// Internally the centres are translated to their centroid and scaled to unit radius; values are
/// scaled back, so d and grad d are in the input's units and frame.
class Hrbf {
 public:
  /// An empty field (size() == 0); value() is 0 everywhere.
  Hrbf() = default;

  /// Fits the m = centres.size() samples (positions, model units, bone rest frame) with their
  /// outward normals (normalised here). Solves the dense (4m + 4)^2 system in double precision
  /// with partial-pivot LU; when the result is not finite or the residual is poor (duplicate,
  /// nearly coincident or degenerate centres), falls back to a Tikhonov-regularised least-squares
  /// solve, so coefficients are always finite. Throws InputError on empty input, size mismatch,
  /// non-finite values or a zero normal. `report`, if given, receives the residuals.
  static Hrbf fit(const std::vector<glm::dvec3>& centres, const std::vector<glm::dvec3>& normals,
                  HrbfFitReport* report = nullptr);

  /// d(x), model units; x in the same frame as the centres.
  double value(const glm::dvec3& x) const;

  /// d(x); `gradient` receives the analytic grad d(x) (dimensionless).
  double valueAndGradient(const glm::dvec3& x, glm::dvec3& gradient) const;

  /// Number of centres m.
  size_t size() const { return alpha_.size(); }

 private:
  // Centres c_k in normalised coordinates (x - origin_) / scale_ and their coefficients alpha_k,
  // beta_k, one array per component so that evaluation vectorises.
  std::vector<double> cx_, cy_, cz_, alpha_, bx_, by_, bz_;
  glm::dvec3 a_{0.0};
  double b_ = 0.0;
  glm::dvec3 origin_{0.0};
  double scale_ = 1.0;
};

}  // namespace isoskin
