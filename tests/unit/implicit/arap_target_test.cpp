#include "isoskin/implicit/arap_target.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "arm_fixture.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/rig/pose_interpolation.h"

namespace isoskin {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Vertex 0 at the apex of a curved, irregular one-ring (vertices 1..7 below it), with
// irregular weights summing to 1, in the rest frame.
struct Ring {
  OneRingWeights rings;
  std::vector<glm::dvec3> rest;
};

Ring curvedRing() {
  Ring r;
  r.rest.push_back(glm::dvec3(0.0));
  const double radii[] = {1.0, 0.6, 1.3, 0.9, 0.7, 1.1, 0.8};
  double total = 0.0;
  for (int i = 0; i < 7; ++i) {
    const double a = 2.0 * kPi * i / 7.0;
    r.rest.emplace_back(radii[i] * std::cos(a), radii[i] * std::sin(a), -0.3 * radii[i]);
    r.rings.ids.push_back(static_cast<uint32_t>(i + 1));
    r.rings.weights.push_back(1.0 + 0.2 * i);
    total += 1.0 + 0.2 * i;
  }
  for (double& w : r.rings.weights)
    w /= total;
  r.rings.offsets = {0, 7};
  for (int i = 0; i < 7; ++i)
    r.rings.offsets.push_back(7);  // the ring's own vertices: no one-ring here
  return r;
}

// A rigid motion of the rest ring.
std::vector<glm::dvec3> moved(const std::vector<glm::dvec3>& rest) {
  const glm::dquat q = glm::angleAxis(1.1, glm::normalize(glm::dvec3(0.3, -1.0, 0.5)));
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& p : rest)
    out.push_back(q * p + glm::dvec3(2.0, -1.0, 0.5));
  return out;
}

TEST(ArapTarget, ARigidlyMovedRingPutsTheVertexBackExactly) {
  const Ring r = curvedRing();
  const std::vector<glm::dvec3> posed = moved(r.rest);
  const glm::dvec3 offset = arapOffset(r.rings, 0, r.rest, posed);
  EXPECT_LT(glm::length(offset), 1e-12);
  // The mean-value kind of target, the ring's weighted centroid, sits below the apex of a
  // curved ring: it would pull the vertex off its place.
  glm::dvec3 centroid(0.0);
  for (uint32_t k = 0; k < 7; ++k)
    centroid += r.rings.weights[k] * posed[r.rings.ids[k]];
  EXPECT_GT(glm::distance(centroid, posed[0]), 0.2);
}

TEST(ArapTarget, AVertexSlidOnItsRingIsPulledBack) {
  const Ring r = curvedRing();
  std::vector<glm::dvec3> posed = moved(r.rest);
  const glm::dquat q = glm::angleAxis(1.1, glm::normalize(glm::dvec3(0.3, -1.0, 0.5)));
  const glm::dvec3 slide = q * glm::dvec3(0.05, 0.03, 0.0);  // in the apex's tangent plane
  posed[0] += slide;
  const glm::dvec3 place = posed[0] - slide;
  // One step goes most of the way back: the slide tilts the fitted rotation by about
  // |slide| / edge, which moves the target by that times the vertex's height over its ring.
  const glm::dvec3 offset = arapOffset(r.rings, 0, r.rest, posed);
  EXPECT_LT(glm::length(offset + slide), 0.5 * glm::length(slide));
  // Repeated, as the relaxation rounds do, it converges to the vertex's place in the ring.
  for (int i = 0; i < 30; ++i)
    posed[0] += arapOffset(r.rings, 0, r.rest, posed);
  EXPECT_LT(glm::distance(posed[0], place), 1e-9);
}

TEST(ArapTarget, ADegenerateRingKeepsTheIdentityAndAnIsolatedVertexStays) {
  Ring r;
  r.rest = {glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(-1.0, 0.0, 0.0)};
  r.rings.ids = {1, 2};
  r.rings.weights = {0.5, 0.5};
  r.rings.offsets = {0, 2, 2, 2};
  std::vector<glm::dvec3> posed = r.rest;
  posed[0].y = 0.1;  // collinear neighbours: no rotation fits; the rest offset is 0
  const glm::dvec3 offset = arapOffset(r.rings, 0, r.rest, posed);
  EXPECT_NEAR(offset.y, -0.1, 1e-12);
  EXPECT_EQ(arapOffset(r.rings, 1, r.rest, posed), glm::dvec3(0.0));
}

TEST(ArapTarget, TheBindPoseStaysAFixedPointOfTheDeformer) {
  ImplicitSkinningParams p;
  p.correction.relaxationTarget = RelaxationTarget::Arap;
  for (const CorrectionMode mode : {CorrectionMode::Stateless, CorrectionMode::Tracking}) {
    p.correction.mode = mode;
    ImplicitDeformer d(test::arm().rig, test::arm().fields, p);
    std::vector<glm::vec3> out;
    d.deform(bindPose(test::arm().rig), out);
    const double tol = 1e-5 * test::arm().rig.boundingDiagonal();
    for (size_t v = 0; v < out.size(); ++v)
      ASSERT_LT(glm::distance(out[v], test::arm().rig.restPositions[v]), tol) << v;
  }
}

}  // namespace
}  // namespace isoskin
