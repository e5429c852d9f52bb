#include "isoskin/fields/hrbf.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analytic_samples.h"
#include "isoskin/base/error.h"
#include "isoskin/fields/compact_support.h"

namespace isoskin {
namespace {

using test::capsuleSamples;
using test::capsuleSdf;
using test::Samples;
using test::sphereSamples;

// Deterministic probe points.
std::vector<glm::dvec3> probes(int n) {
  std::vector<glm::dvec3> out;
  uint32_t state = 12345u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1u << 24);
  };
  for (int i = 0; i < n; ++i)
    out.push_back(glm::dvec3(next(), next(), next()));
  return out;
}

double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
  return glm::degrees(std::acos(glm::clamp(c, -1.0, 1.0)));
}

void expectInterpolates(const Hrbf& h, const Samples& s) {
  for (size_t k = 0; k < s.points.size(); ++k) {
    glm::dvec3 g;
    const double d = h.valueAndGradient(s.points[k], g);
    EXPECT_NEAR(d, 0.0, 1e-8) << "centre " << k;
    EXPECT_LT(angleDegrees(g, s.normals[k]), 1e-3) << "centre " << k;
  }
}

// Max |d - sdf| over points whose exact distance is within 0.2 of the surface.
template <typename Sdf>
double maxErrorNearSurface(const Hrbf& h, Sdf sdf, const glm::dvec3& lo, const glm::dvec3& hi,
                           int* count) {
  double worst = 0.0;
  *count = 0;
  for (const glm::dvec3& u : probes(20000)) {
    const glm::dvec3 p = lo + u * (hi - lo);
    const double exact = sdf(p);
    if (std::abs(exact) > 0.2) continue;
    ++*count;
    worst = std::max(worst, std::abs(h.value(p) - exact));
  }
  return worst;
}

TEST(Hrbf, SphereInterpolatesAndApproximatesDistance) {
  const Samples s = sphereSamples(150);
  HrbfFitReport report;
  const Hrbf h = Hrbf::fit(s.points, s.normals, &report);
  EXPECT_EQ(h.size(), 150u);
  EXPECT_FALSE(report.regularised);
  EXPECT_LT(report.maxValueResidual, 1e-8);
  EXPECT_LT(report.maxAngleDegrees, 1e-3);
  expectInterpolates(h, s);
  EXPECT_LT(h.value(glm::dvec3(0.0)), 0.0);  // inside is negative
  EXPECT_GT(h.value(glm::dvec3(3.0, 0.0, 0.0)), 0.0);
  int count = 0;
  const double err = maxErrorNearSurface(
      h, [](const glm::dvec3& p) { return glm::length(p) - 1.0; }, glm::dvec3(-1.3),
      glm::dvec3(1.3), &count);
  EXPECT_GT(count, 1000);
  RecordProperty("sphere_max_abs_error", std::to_string(err));
  EXPECT_LT(err, 1.5e-2);  // measured 0.0120 (150 samples)
}

TEST(Hrbf, CapsuleInterpolatesAndApproximatesDistance) {
  const Samples s = capsuleSamples();
  HrbfFitReport report;
  const Hrbf h = Hrbf::fit(s.points, s.normals, &report);
  EXPECT_FALSE(report.regularised);
  EXPECT_LT(report.maxValueResidual, 1e-8);
  EXPECT_LT(report.maxAngleDegrees, 1e-3);
  expectInterpolates(h, s);
  EXPECT_LT(h.value(glm::dvec3(0.0, 0.0, 1.0)), 0.0);
  int count = 0;
  const double err = maxErrorNearSurface(h, capsuleSdf, glm::dvec3(-1.3, -1.3, -3.3),
                                         glm::dvec3(1.3, 1.3, 3.3), &count);
  EXPECT_GT(count, 1000);
  RecordProperty("capsule_max_abs_error", std::to_string(err));
  EXPECT_LT(err, 2.5e-2);  // measured 0.0156 (172 samples)
}

TEST(Hrbf, GradientMatchesCentralDifferences) {
  const Samples s = capsuleSamples();
  const Hrbf h = Hrbf::fit(s.points, s.normals);
  const double eps = 1e-6;
  for (const glm::dvec3& u : probes(50)) {
    const glm::dvec3 p = glm::dvec3(-2.0, -2.0, -4.0) + u * glm::dvec3(4.0, 4.0, 8.0);
    glm::dvec3 g;
    h.valueAndGradient(p, g);
    for (int i = 0; i < 3; ++i) {
      glm::dvec3 e(0.0);
      e[i] = eps;
      const double fd = (h.value(p + e) - h.value(p - e)) / (2.0 * eps);
      EXPECT_NEAR(g[i], fd, 1e-5 * (1.0 + std::abs(fd))) << "axis " << i;
    }
  }
}

void expectFiniteEverywhere(const Hrbf& h) {
  for (const glm::dvec3& u : probes(500)) {
    glm::dvec3 g;
    const double d = h.valueAndGradient(glm::dvec3(-3.0) + 6.0 * u, g);
    ASSERT_TRUE(std::isfinite(d));
    ASSERT_TRUE(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z));
  }
}

TEST(Hrbf, DuplicateSamplesStayFinite) {
  Samples s = sphereSamples(60);
  const Samples copy = s;
  s.points.insert(s.points.end(), copy.points.begin(), copy.points.begin() + 10);
  s.normals.insert(s.normals.end(), copy.normals.begin(), copy.normals.begin() + 10);
  // A nearly coincident sample with a different normal, too.
  s.points.push_back(copy.points[20] + glm::dvec3(1e-12, 0.0, 0.0));
  s.normals.push_back(glm::normalize(copy.normals[20] + glm::dvec3(0.3, 0.0, 0.0)));
  HrbfFitReport report;
  const Hrbf h = Hrbf::fit(s.points, s.normals, &report);
  EXPECT_TRUE(report.regularised);
  EXPECT_TRUE(std::isfinite(report.maxValueResidual));
  EXPECT_LT(report.maxValueResidual, 1e-2);
  expectFiniteEverywhere(h);
  EXPECT_LT(h.value(glm::dvec3(0.0)), 0.0);
  EXPECT_GT(h.value(glm::dvec3(2.0, 0.0, 0.0)), 0.0);
}

TEST(Hrbf, CollinearAndSingleSamplesStayFinite) {
  Samples line;
  for (int i = 0; i < 8; ++i) {
    line.points.push_back(glm::dvec3(0.0, 0.0, 0.5 * i));
    line.normals.push_back(glm::dvec3(1.0, 0.0, 0.0));
  }
  expectFiniteEverywhere(Hrbf::fit(line.points, line.normals));
  const Hrbf one = Hrbf::fit({glm::dvec3(1.0, 2.0, 3.0)}, {glm::dvec3(0.0, 0.0, 2.0)});
  expectFiniteEverywhere(one);
  EXPECT_NEAR(one.value(glm::dvec3(1.0, 2.0, 3.0)), 0.0, 1e-12);
  EXPECT_NEAR(one.value(glm::dvec3(1.0, 2.0, 3.5)), 0.5, 1e-12);  // a plane through the point
}

TEST(Hrbf, RejectsBadInput) {
  EXPECT_THROW(Hrbf::fit({}, {}), InputError);
  EXPECT_THROW(Hrbf::fit({glm::dvec3(0.0)}, {}), InputError);
  EXPECT_THROW(Hrbf::fit({glm::dvec3(NAN, 0.0, 0.0)}, {glm::dvec3(1.0, 0.0, 0.0)}), InputError);
  EXPECT_THROW(Hrbf::fit({glm::dvec3(0.0)}, {glm::dvec3(INFINITY, 0.0, 0.0)}), InputError);
  EXPECT_THROW(Hrbf::fit({glm::dvec3(0.0)}, {glm::dvec3(0.0)}), InputError);
  EXPECT_EQ(Hrbf().value(glm::dvec3(1.0)), 0.0);
}

TEST(CompactSupport, EndpointsAndMidpoint) {
  for (double r : {0.5, 1.0, 3.0}) {
    EXPECT_DOUBLE_EQ(compactSupport(-r, r), 1.0);
    EXPECT_DOUBLE_EQ(compactSupport(0.0, r), 0.5);
    EXPECT_DOUBLE_EQ(compactSupport(r, r), 0.0);
    EXPECT_DOUBLE_EQ(compactSupport(-2.0 * r, r), 1.0);
    EXPECT_DOUBLE_EQ(compactSupport(2.0 * r, r), 0.0);
    EXPECT_DOUBLE_EQ(compactSupportDerivative(-r, r), 0.0);
    EXPECT_DOUBLE_EQ(compactSupportDerivative(0.0, r), -15.0 / (16.0 * r));
    EXPECT_DOUBLE_EQ(compactSupportDerivative(r, r), 0.0);
  }
}

TEST(CompactSupport, ContinuousAndDerivativeMatchesFiniteDifferences) {
  const double r = 1.7;
  const double h = 1e-7;
  for (double edge : {-r, r}) {  // C0 and C1 across the ends of the support
    EXPECT_NEAR(compactSupport(edge - h, r), compactSupport(edge + h, r), 1e-12);
    EXPECT_NEAR(compactSupportDerivative(edge - h, r), compactSupportDerivative(edge + h, r),
                1e-10);
  }
  for (double x = -2.0 * r; x <= 2.0 * r; x += 0.01) {
    const double fd = (compactSupport(x + h, r) - compactSupport(x - h, r)) / (2.0 * h);
    EXPECT_NEAR(compactSupportDerivative(x, r), fd, 1e-6) << "x = " << x;
    EXPECT_LE(compactSupportDerivative(x, r), 0.0);  // monotone decreasing
  }
}

TEST(CompactSupport, FieldIsHalfOnSurfaceAndGradientPointsInward) {
  const Samples s = sphereSamples(100);
  const Hrbf h = Hrbf::fit(s.points, s.normals);
  const glm::dvec3 p = s.points[37];
  glm::dvec3 g;
  const double d = h.valueAndGradient(p, g);
  const FieldSample f = compactField(d, g, 0.5);
  EXPECT_NEAR(f.value, 0.5, 1e-8);
  EXPECT_LT(glm::dot(f.gradient, p), 0.0);  // inward, against the outward normal
  EXPECT_NEAR(glm::length(f.gradient), 15.0 / (16.0 * 0.5), 1e-6);
  EXPECT_NEAR(compactField(h.value(glm::dvec3(0.0)), g, 0.5).value, 1.0, 1e-12);
  EXPECT_NEAR(compactField(h.value(glm::dvec3(3.0, 0, 0)), g, 0.5).value, 0.0, 1e-12);
}

}  // namespace
}  // namespace isoskin
