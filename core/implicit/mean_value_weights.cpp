#include "isoskin/implicit/mean_value_weights.h"

#include <algorithm>
#include <cmath>

namespace isoskin {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

std::vector<double> uniform(size_t n) {
  return std::vector<double>(n, n == 0 ? 0.0 : 1.0 / static_cast<double>(n));
}

}  // namespace

std::vector<double> meanValueCoordinates(const std::vector<glm::dvec2>& polygon,
                                         const glm::dvec2& x) {
  const size_t n = polygon.size();
  if (n == 0) return {};
  std::vector<glm::dvec2> d(n);
  std::vector<double> r(n);
  for (size_t i = 0; i < n; ++i) {
    d[i] = polygon[i] - x;
    r[i] = glm::length(d[i]);
    if (!(r[i] > 1e-12 * (glm::length(polygon[i]) + glm::length(x) + 1.0))) return uniform(n);
  }
  // tan(a_i / 2) = sin a_i / (1 + cos a_i) = cross / (r_i r_{i+1} + dot), stable for a_i < pi.
  std::vector<double> halfTan(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (i + 1) % n;
    const double denom = r[i] * r[k] + glm::dot(d[i], d[k]);
    if (!(std::abs(denom) > 1e-300)) return uniform(n);  // x on the segment's far side
    halfTan[i] = cross2(d[i], d[k]) / denom;
  }
  std::vector<double> w(n);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    w[i] = (halfTan[(i + n - 1) % n] + halfTan[i]) / r[i];
    sum += w[i];
  }
  if (!(std::abs(sum) > 1e-300) || !std::isfinite(sum)) return uniform(n);
  for (double& wi : w)
    wi /= sum;
  return w;
}

OneRingWeights meanValueWeights(const RestMesh& mesh, const std::vector<glm::dvec3>& positions,
                                const std::vector<glm::dvec3>& normals) {
  const size_t n = mesh.neighbours.vertexCount();
  OneRingWeights out;
  out.offsets.reserve(n + 1);
  out.closedFan.assign(n, false);
  std::vector<uint32_t> ring;
  for (size_t v = 0; v < n; ++v) {
    std::vector<double> w;
    if (mesh.fan[v] == VertexFan::Closed) {
      out.closedFan[v] = true;
      ring.assign(mesh.fans.ids.begin() + mesh.fans.offsets[v],
                  mesh.fans.ids.begin() + mesh.fans.offsets[v + 1]);
      // Project the ring on the rest tangent plane through v: 2D coordinates in (t1, t2).
      const glm::dvec3 nrm = normals[v];
      const glm::dvec3 helper = std::abs(nrm.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      const glm::dvec3 t1 = glm::normalize(glm::cross(nrm, helper));
      const glm::dvec3 t2 = glm::cross(nrm, t1);
      std::vector<glm::dvec2> polygon;
      polygon.reserve(ring.size());
      for (const uint32_t u : ring) {
        const glm::dvec3 e = positions[u] - positions[v];
        polygon.emplace_back(glm::dot(e, t1), glm::dot(e, t2));
      }
      w = meanValueCoordinates(polygon, glm::dvec2(0.0));
      // A ring that folds over in the tangent plane (not star-shaped from v) can give
      // negative weights; uniform weights are the safe choice there.
      if (std::any_of(w.begin(), w.end(), [](double x) { return !(x >= 0.0); }))
        w = uniform(ring.size());
    } else {
      ring.assign(mesh.neighbours.ids.begin() + mesh.neighbours.offsets[v],
                  mesh.neighbours.ids.begin() + mesh.neighbours.offsets[v + 1]);
      w = uniform(ring.size());
    }
    out.ids.insert(out.ids.end(), ring.begin(), ring.end());
    out.weights.insert(out.weights.end(), w.begin(), w.end());
    out.offsets.push_back(static_cast<uint32_t>(out.ids.size()));
  }
  return out;
}

}  // namespace isoskin
