#include "isoskin/implicit/edge_restoration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "arm_fixture.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/arap_target.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/skinning/skinning.h"
#include "test_models.h"

namespace isoskin {
namespace {

constexpr double kRadius = 2.0;

// A patch of a cylinder of radius 2 about y (rest frame): an n x n grid over angle u in
// [-0.8, 0.8] and height y in [-1.5, 1.5], two triangles a cell, facing out.
struct Patch {
  int n = 13;
  std::vector<glm::dvec3> rest;
  std::vector<glm::uvec3> triangles;
  VertexRows rings;
  glm::dvec3 at(double u, double y) const {
    return {kRadius * std::sin(u), y, kRadius * std::cos(u)};
  }
  size_t id(int i, int j) const { return static_cast<size_t>(i * n + j); }
  bool interior(size_t v) const {
    const int i = static_cast<int>(v) / n, j = static_cast<int>(v) % n;
    return i > 0 && j > 0 && i < n - 1 && j < n - 1;
  }
  double u(int j) const { return -0.8 + 1.6 * j / (n - 1); }
  double y(int i) const { return -1.5 + 3.0 * i / (n - 1); }
};

Patch cylinderPatch() {
  Patch p;
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j)
      p.rest.push_back(p.at(p.u(j), p.y(i)));
  std::vector<std::vector<uint32_t>> around(p.rest.size());
  auto link = [&](size_t a, size_t b) {
    around[a].push_back(static_cast<uint32_t>(b));
    around[b].push_back(static_cast<uint32_t>(a));
  };
  for (int i = 0; i + 1 < p.n; ++i)
    for (int j = 0; j + 1 < p.n; ++j) {
      const auto a = static_cast<uint32_t>(p.id(i, j)), b = static_cast<uint32_t>(p.id(i, j + 1)),
                 c = static_cast<uint32_t>(p.id(i + 1, j + 1)),
                 d = static_cast<uint32_t>(p.id(i + 1, j));
      p.triangles.emplace_back(a, c, b);
      p.triangles.emplace_back(a, d, c);
      link(a, b);
      link(a, d);
      link(a, c);
    }
  for (int i = 0; i < p.n; ++i)
    link(p.id(i, p.n - 1), p.id(std::min(i + 1, p.n - 1), p.n - 1));
  for (int j = 0; j + 1 < p.n; ++j)
    link(p.id(p.n - 1, j), p.id(p.n - 1, j + 1));
  for (auto& a : around) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  for (size_t v = 0; v < around.size(); ++v) {
    for (const uint32_t u : around[v])
      if (u != v) p.rings.ids.push_back(u);
    p.rings.offsets.push_back(static_cast<uint32_t>(p.rings.ids.size()));
  }
  return p;
}

double meanDistortion(const Patch& p, const std::vector<glm::dvec3>& x) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t v = 0; v < x.size(); ++v)
    for (uint32_t k = p.rings.offsets[v]; k < p.rings.offsets[v + 1]; ++k) {
      const uint32_t u = p.rings.ids[k];
      sum += std::abs(glm::distance(x[v], x[u]) / glm::distance(p.rest[v], p.rest[u]) - 1.0);
      ++count;
    }
  return sum / static_cast<double>(count);
}

// The patch turned and moved as a whole.
std::vector<glm::dvec3> rigidly(const std::vector<glm::dvec3>& rest) {
  const glm::dquat q = glm::angleAxis(0.9, glm::normalize(glm::dvec3(0.4, 1.0, -0.2)));
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& r : rest)
    out.push_back(q * r + glm::dvec3(-1.0, 3.0, 0.5));
  return out;
}

const std::vector<bool> kNoneFixed(169, false);

TEST(EdgeRestoration, SkinMovedRigidlyStaysWhereItIs) {
  const Patch p = cylinderPatch();
  const std::vector<glm::dvec3> posed = rigidly(p.rest);
  std::vector<glm::dvec3> x = posed;
  restoreEdgeLengths(p.rings, p.rest, p.triangles, kNoneFixed, 30, 10.0, x);
  for (size_t v = 0; v < x.size(); ++v)
    EXPECT_LT(glm::distance(x[v], posed[v]), 1e-9) << v;
}

TEST(EdgeRestoration, SkinSlidAlongItselfIsSpreadBackOverTheSameSurface) {
  const Patch p = cylinderPatch();
  // Every interior vertex slid along the cylinder by a smooth swirl of up to a third of an
  // edge, so it stays on the surface while its edges stretch and squeeze.
  std::vector<glm::dvec3> x = p.rest;
  for (int i = 1; i + 1 < p.n; ++i)
    for (int j = 1; j + 1 < p.n; ++j) {
      const double s = std::sin(0.9 * i) * std::cos(1.3 * j);
      x[p.id(i, j)] = p.at(p.u(j) + 0.04 * s, p.y(i) + 0.08 * std::cos(0.7 * i + j));
    }
  const double before = meanDistortion(p, x);
  ASSERT_GT(before, 0.05);
  restoreEdgeLengths(p.rings, p.rest, p.triangles, kNoneFixed, 30, 10.0, x);
  EXPECT_LT(meanDistortion(p, x), 0.2 * before);
  // It slid back along the skin, not off it: every vertex within a small fraction of an edge
  // (0.25) of the cylinder.
  for (size_t v = 0; v < x.size(); ++v)
    EXPECT_LT(std::abs(std::hypot(x[v].x, x[v].z) - kRadius), 0.01) << v;
}

TEST(EdgeRestoration, SkinMovedAcrossItselfKeepsItsPlace) {
  const Patch p = cylinderPatch();
  // A bump: the middle vertex and its ring pushed out along the normal, as a correction that
  // takes skin onto an iso-surface would. The edge lengths would have it flat again; the
  // vertices are held across the skin.
  std::vector<glm::dvec3> x = p.rest;
  const size_t middle = p.id(p.n / 2, p.n / 2);
  const double lift = 0.1;
  x[middle] *= (kRadius + lift) / kRadius;
  for (uint32_t k = p.rings.offsets[middle]; k < p.rings.offsets[middle + 1]; ++k)
    x[p.rings.ids[k]] *= (kRadius + 0.5 * lift) / kRadius;
  restoreEdgeLengths(p.rings, p.rest, p.triangles, kNoneFixed, 30, 10.0, x);
  EXPECT_GT(std::hypot(x[middle].x, x[middle].z) - kRadius, 0.8 * lift);
  // With no hold across the skin the same solve takes the bump down by 30% or more.
  std::vector<glm::dvec3> loose = p.rest;
  loose[middle] *= (kRadius + lift) / kRadius;
  for (uint32_t k = p.rings.offsets[middle]; k < p.rings.offsets[middle + 1]; ++k)
    loose[p.rings.ids[k]] *= (kRadius + 0.5 * lift) / kRadius;
  restoreEdgeLengths(p.rings, p.rest, p.triangles, kNoneFixed, 200, 0.0, loose);
  EXPECT_LT(std::hypot(loose[middle].x, loose[middle].z) - kRadius, 0.7 * lift);
}

TEST(EdgeRestoration, FixedVerticesKeepTheirPositionsToTheBit) {
  const Patch p = cylinderPatch();
  std::vector<glm::dvec3> x = p.rest;
  std::vector<bool> fixed(x.size(), false);
  for (size_t v = 0; v < x.size(); ++v)
    if (p.interior(v)) x[v] += glm::dvec3(0.03 * std::sin(1.7 * v), 0.05 * std::cos(v), 0.0);
  for (size_t v = 0; v < x.size(); v += 5)
    fixed[v] = true;
  const std::vector<glm::dvec3> before = x;
  restoreEdgeLengths(p.rings, p.rest, p.triangles, fixed, 30, 10.0, x);
  size_t moved = 0;
  for (size_t v = 0; v < x.size(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(x[v], before[v]) << v;
    } else if (glm::distance(x[v], before[v]) > 1e-4) {
      ++moved;
    }
  }
  EXPECT_GT(moved, 50u);
}

// The solve minimises the energy its header states: at the result, every free vertex's gradient
// of that energy (the rotations fitted to the input, fixed neighbours constant) is zero, checked
// by central differences of the energy written out from its definition.
TEST(EdgeRestoration, TheResultMinimisesTheStatedEnergy) {
  const Patch p = cylinderPatch();
  // The patch bent and twisted unevenly, so the fitted rotations differ from vertex to vertex.
  std::vector<glm::dvec3> input;
  for (size_t v = 0; v < p.rest.size(); ++v) {
    const glm::dvec3 r = p.rest[v];
    const double a = 0.4 * r.y + 0.1 * r.x * r.x;
    input.emplace_back(r.x * std::cos(a) - r.z * std::sin(a), 1.1 * r.y + 0.05 * r.x,
                       r.x * std::sin(a) + r.z * std::cos(a));
  }
  std::vector<bool> fixed(input.size(), false);
  for (size_t v = 0; v < fixed.size(); v += 7)
    fixed[v] = true;
  const double hold = 10.0;
  std::vector<glm::dvec3> x = input;
  restoreEdgeLengths(p.rings, p.rest, p.triangles, fixed, 2000, hold, x);

  std::vector<glm::dvec3> normal(x.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : p.triangles)
    for (int k = 0; k < 3; ++k)
      normal[t[k]] += glm::cross(input[t.y] - input[t.x], input[t.z] - input[t.x]);
  std::vector<glm::dmat3> rotation(x.size());
  std::vector<double> stiffness(x.size(), 0.0);
  for (size_t i = 0; i < x.size(); ++i) {
    normal[i] = glm::normalize(normal[i]);
    glm::dmat3 cov(0.0);
    for (uint32_t k = p.rings.offsets[i]; k < p.rings.offsets[i + 1]; ++k) {
      const uint32_t j = p.rings.ids[k];
      const glm::dvec3 e = p.rest[i] - p.rest[j];
      cov += glm::outerProduct(e, input[i] - input[j]) / glm::dot(e, e);
      stiffness[i] += 1.0 / glm::dot(e, e);
    }
    rotation[i] = bestRotation(cov);
  }
  auto energy = [&](const std::vector<glm::dvec3>& y) {
    double e = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
      for (uint32_t k = p.rings.offsets[i]; k < p.rings.offsets[i + 1]; ++k) {
        const uint32_t j = p.rings.ids[k];
        const glm::dvec3 r = p.rest[i] - p.rest[j], d = (y[i] - y[j]) - rotation[i] * r;
        e += glm::dot(d, d) / glm::dot(r, r);
      }
      const glm::dvec3 off = y[i] - input[i];
      const double across = glm::dot(normal[i], off);
      e += stiffness[i] * (hold * across * across + 0.01 * glm::dot(off, off));
    }
    return e;
  };
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    scale = std::max(scale, stiffness[i]);
    if (fixed[i]) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const double h = 1e-6;
      std::vector<glm::dvec3> up = x, down = x;
      up[i][axis] += h;
      down[i][axis] -= h;
      worst = std::max(worst, std::abs(energy(up) - energy(down)) / (2.0 * h));
    }
  }
  // Against the energy's own scale: a vertex displaced by 0.01 of an edge (~0.13 here) would
  // see a gradient of about 2 x stiffness x 0.01 x 0.13.
  EXPECT_LT(worst, 1e-3 * scale * 0.13) << "largest gradient of the energy at a free vertex";
  // And the input itself is no minimum: the test can tell.
  double before = 0.0;
  for (size_t i = 0; i < input.size() && before == 0.0; ++i) {
    if (fixed[i]) continue;
    std::vector<glm::dvec3> up = input, down = input;
    up[i].x += 1e-6;
    down[i].x -= 1e-6;
    before = std::abs(energy(up) - energy(down)) / 2e-6;
  }
  EXPECT_GT(before, 1e-3 * scale * 0.13);
}

TEST(EdgeRestoration, RefusesArraysOfAnotherMesh) {
  const Patch p = cylinderPatch();
  std::vector<glm::dvec3> x(p.rest.size() - 1);
  EXPECT_THROW(restoreEdgeLengths(p.rings, p.rest, p.triangles, kNoneFixed, 30, 10.0, x),
               std::invalid_argument);
}

TEST(BestRotation, RecoversATurnAndNeverReflects) {
  const glm::dquat q = glm::angleAxis(2.3, glm::normalize(glm::dvec3(-0.5, 0.2, 1.0)));
  const glm::dvec3 edges[] = {{1, 0, 0}, {0.2, 1, 0}, {0.1, -0.3, 0.8}, {-0.6, 0.4, 0.2}};
  glm::dmat3 cov(0.0), mirrored(0.0);
  for (const glm::dvec3& e : edges) {
    cov += glm::outerProduct(e, q * e);
    mirrored += glm::outerProduct(e, glm::dvec3(e.x, e.y, -e.z));
  }
  const glm::dmat3 r = bestRotation(cov), expected = glm::mat3_cast(q);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(r[c][k], expected[c][k], 1e-12);
  EXPECT_NEAR(glm::determinant(bestRotation(mirrored)), 1.0, 1e-12);
  EXPECT_EQ(bestRotation(glm::outerProduct(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0))),
            glm::dmat3(1.0));
}

// A real character tracked along its clip: cesium_man's walk at frame 20. The fields move its
// skin one vertex at a time; with the restoration the skin shown has edges much nearer their rest
// lengths (the quality table's mean edge distortion over the clip: 0.026 to 0.020, DQS 0.026),
// with no more crossings and the same volume.
TEST(EdgeRestoration, ACharactersTrackedSkinKeepsItsEdgeLengths) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("cesium_man/cesium_man.gltf"), report);
  const AnimationClip& clip = rig.clips[0];
  const PoseAtFrame poseAt = [&](int f) { return clipPose(rig, clip, static_cast<float>(f) / 30); };
  ImplicitSkinningParams on = test::trackingParams(), off = on;
  off.correction.edgeRestorationIterations = 0;
  const BakedFields fields = fitAndBakeFields(rig, on);
  const QualityRest rest = makeQualityRest(rig);
  std::vector<glm::vec3> withIt, without, dqs;
  ImplicitDeformer(rig, fields, on).deformFrame(20, poseAt, withIt);
  ImplicitDeformer(rig, fields, off).deformFrame(20, poseAt, without);
  skinDqs(rig, skinningMatrices(rig, poseAt(20)), dqs);
  const QualityMetrics a = measureQuality(rest, withIt, {});
  const QualityMetrics b = measureQuality(rest, without, {});
  const QualityMetrics d = measureQuality(rest, dqs, {});
  std::printf(
      "cesium_man walk frame 20, tracked: mean / max edge distortion %.4f / %.3f with the "
      "restoration, %.4f / %.3f without, DQS %.4f / %.3f; pairs %zu, %zu, DQS %zu\n",
      a.meanEdgeDistortion, a.maxEdgeDistortion, b.meanEdgeDistortion, b.maxEdgeDistortion,
      d.meanEdgeDistortion, d.maxEdgeDistortion, a.selfIntersections, b.selfIntersections,
      d.selfIntersections);
  EXPECT_LT(a.meanEdgeDistortion, 0.85 * b.meanEdgeDistortion);
  EXPECT_LT(a.meanEdgeDistortion, d.meanEdgeDistortion);
  EXPECT_LE(a.selfIntersections, b.selfIntersections);
  ASSERT_TRUE(a.volumeRatio && b.volumeRatio);
  EXPECT_NEAR(*a.volumeRatio, *b.volumeRatio, 0.005);
}

}  // namespace
}  // namespace isoskin
