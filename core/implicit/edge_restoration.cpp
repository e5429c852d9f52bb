#include "isoskin/implicit/edge_restoration.h"

#include <stdexcept>

#include "for_each_welded.h"
#include "isoskin/implicit/arap_target.h"

namespace isoskin {

namespace {

// Keeps a piece that nothing else holds (no normal term along its tangents) where it is; small
// against the edges, so it barely holds what they move.
constexpr double kPull = 0.01;

double dot(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double s = 0.0;  // in order: the same sum at any thread count
  for (size_t i = 0; i < a.size(); ++i)
    s += glm::dot(a[i], b[i]);
  return s;
}

}  // namespace

void restoreEdgeLengths(const VertexRows& rings, const std::vector<glm::dvec3>& rest,
                        const std::vector<glm::uvec3>& triangles, const std::vector<bool>& fixed,
                        int iterations, double normalHold, std::vector<glm::dvec3>& positions) {
  const size_t n = positions.size();
  if (rings.vertexCount() != n || rest.size() != n || fixed.size() != n)
    throw std::invalid_argument("restoreEdgeLengths: one entry per welded vertex in every array");
  const std::vector<glm::dvec3> p = positions;
  std::vector<glm::dvec3> normal(n, glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 area = glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]);
    for (int k = 0; k < 3; ++k)
      normal[t[k]] += area;
  }
  std::vector<double> weight(rings.ids.size()), stiffness(n, 0.0);
  std::vector<char> free(n);  // not vector<bool>: written in parallel
  std::vector<glm::dmat3> rotation(n);
  forEachWelded(n, [&](size_t i) {
    glm::dmat3 cov(0.0);
    for (uint32_t k = rings.offsets[i]; k < rings.offsets[i + 1]; ++k) {
      const uint32_t j = rings.ids[k];
      const glm::dvec3 e = rest[i] - rest[j];
      const double l2 = glm::dot(e, e);
      weight[k] = l2 > 0.0 ? 1.0 / l2 : 0.0;
      stiffness[i] += weight[k];
      cov += weight[k] * glm::outerProduct(e, p[i] - p[j]);
    }
    rotation[i] = bestRotation(cov);
    const double l = glm::length(normal[i]);
    normal[i] = l > 0.0 ? normal[i] / l : glm::dvec3(0.0);
    free[i] = !fixed[i] && stiffness[i] > 0.0;
  });
  // A_i v = k_i (normalHold (n_i . v) n_i + kPull v): the terms that hold vertex i to p_i.
  auto hold = [&](size_t i, const glm::dvec3& v) {
    return stiffness[i] * (normalHold * glm::dot(normal[i], v) * normal[i] + kPull * v);
  };
  // The system's rows of the free vertices (Eq. 9 with the hold added); fixed rows are 0.
  auto apply = [&](const std::vector<glm::dvec3>& v, std::vector<glm::dvec3>& out) {
    forEachWelded(n, [&](size_t i) {
      if (!free[i]) {
        out[i] = glm::dvec3(0.0);
        return;
      }
      glm::dvec3 s = hold(i, v[i]);
      for (uint32_t k = rings.offsets[i]; k < rings.offsets[i + 1]; ++k)
        s += 2.0 * weight[k] * (v[i] - v[rings.ids[k]]);
      out[i] = s;
    });
  };
  std::vector<glm::dvec3> rhs(n), residual(n), z(n), direction(n), product(n);
  std::vector<double> diagonal(n);
  apply(positions, product);
  forEachWelded(n, [&](size_t i) {
    if (!free[i]) {
      residual[i] = z[i] = glm::dvec3(0.0);
      return;
    }
    rhs[i] = hold(i, p[i]);
    for (uint32_t k = rings.offsets[i]; k < rings.offsets[i + 1]; ++k) {
      const uint32_t j = rings.ids[k];
      rhs[i] += weight[k] * ((rotation[i] + rotation[j]) * (rest[i] - rest[j]));
    }
    residual[i] = rhs[i] - product[i];
    diagonal[i] = 2.0 * stiffness[i] + stiffness[i] * (normalHold + kPull);
    z[i] = residual[i] / diagonal[i];
  });
  direction = z;
  double rz = dot(residual, z);
  // Converged: p already solves the system to rounding (at rest, or where the whole skin only
  // turned), so it stays to the bit; the test is over the whole skin, not per vertex.
  double scale = 0.0;
  for (size_t i = 0; i < n; ++i)
    if (free[i]) scale += glm::dot(rhs[i], rhs[i]) / diagonal[i];
  const double tolerance = 1e-20 * scale;
  for (int it = 0; it < iterations && rz > tolerance; ++it) {
    apply(direction, product);
    const double curvature = dot(direction, product);
    if (!(curvature > 0.0)) break;
    const double alpha = rz / curvature;
    forEachWelded(n, [&](size_t i) {
      if (!free[i]) return;
      positions[i] += alpha * direction[i];
      residual[i] -= alpha * product[i];
      z[i] = residual[i] / diagonal[i];
    });
    const double next = dot(residual, z);
    const double beta = next / rz;
    rz = next;
    forEachWelded(n, [&](size_t i) { direction[i] = z[i] + beta * direction[i]; });
  }
}

}  // namespace isoskin
