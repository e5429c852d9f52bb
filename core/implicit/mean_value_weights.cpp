#include "isoskin/implicit/mean_value_weights.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace isoskin {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

std::vector<double> uniform(size_t n) {
  return std::vector<double>(n, n == 0 ? 0.0 : 1.0 / static_cast<double>(n));
}

// The fan around a vertex from its triangles' opposite edges (a -> b, counter-clockwise):
// the ring in order when the edges close one loop, else empty.
std::vector<uint32_t> orderFan(const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::vector<uint32_t> ring;
  if (edges.size() < 3) return ring;
  for (size_t i = 0; i < edges.size(); ++i)
    for (size_t j = i + 1; j < edges.size(); ++j)
      if (edges[i].first == edges[j].first || edges[i].second == edges[j].second) return ring;
  ring.push_back(edges[0].first);
  uint32_t current = edges[0].second;
  while (ring.size() < edges.size()) {
    if (current == ring.front()) return {};  // closed early: more than one loop
    ring.push_back(current);
    const auto next = std::find_if(edges.begin(), edges.end(),
                                   [current](const auto& e) { return e.first == current; });
    if (next == edges.end()) return {};  // open fan: a boundary vertex
    current = next->second;
  }
  if (current != ring.front()) return {};
  return ring;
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

OneRingWeights meanValueWeights(const std::vector<glm::dvec3>& positions,
                                const std::vector<glm::uvec3>& triangles,
                                const std::vector<glm::dvec3>& normals) {
  const size_t n = positions.size();
  // Triangles around each vertex, in compressed rows.
  std::vector<uint32_t> count(n + 1, 0);
  for (const glm::uvec3& t : triangles)
    for (int c = 0; c < 3; ++c)
      ++count[t[c] + 1];
  for (size_t v = 0; v < n; ++v)
    count[v + 1] += count[v];
  std::vector<uint32_t> around(count.back());
  std::vector<uint32_t> fill(count.begin(), count.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      around[fill[triangles[t][c]]++] = static_cast<uint32_t>(t);

  OneRingWeights out;
  out.offsets.reserve(n + 1);
  out.closedFan.assign(n, false);
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (size_t v = 0; v < n; ++v) {
    edges.clear();
    for (uint32_t k = count[v]; k < count[v + 1]; ++k) {
      const glm::uvec3& t = triangles[around[k]];
      const int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      const uint32_t a = t[(c + 1) % 3], b = t[(c + 2) % 3];
      if (a == v || b == v || a == b) continue;  // a collapsed triangle
      edges.emplace_back(a, b);
    }
    std::vector<uint32_t> ring = orderFan(edges);
    std::vector<double> w;
    if (!ring.empty()) {
      out.closedFan[v] = true;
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
      for (const auto& e : edges) {
        ring.push_back(e.first);
        ring.push_back(e.second);
      }
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      w = uniform(ring.size());
    }
    out.ids.insert(out.ids.end(), ring.begin(), ring.end());
    out.weights.insert(out.weights.end(), w.begin(), w.end());
    out.offsets.push_back(static_cast<uint32_t>(out.ids.size()));
  }
  return out;
}

}  // namespace isoskin
