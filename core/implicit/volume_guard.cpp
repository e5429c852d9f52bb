#include "isoskin/implicit/volume_guard.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solve_monotone.h"

namespace isoskin {
namespace {

bool anyPositive(const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(), [](double x) { return x > 0.0; });
}

}  // namespace

VolumeGuard::VolumeGuard(const RestMesh& mesh) : neighbours_(mesh.neighbours) {
  std::vector<int> closedIndex(mesh.componentClosed.size(), -1);
  for (size_t c = 0; c < mesh.componentClosed.size(); ++c)
    if (mesh.componentClosed[c]) {
      closedIndex[c] = static_cast<int>(triangles_.size());
      triangles_.emplace_back();
    }
  component_.assign(mesh.positions.size(), -1);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int k = closedIndex[mesh.triangleComponent[t]];
    if (k < 0) continue;
    const glm::uvec3 c = mesh.triangles[t];
    triangles_[k].push_back(c);
    component_[c.x] = component_[c.y] = component_[c.z] = k;
  }
  std::vector<glm::dvec3> rest(mesh.positions.begin(), mesh.positions.end());
  for (const std::vector<glm::uvec3>& tris : triangles_)
    restVolume_.push_back(signedVolume(tris, rest));
}

std::vector<glm::dvec3> VolumeGuard::areaNormals(const std::vector<glm::dvec3>& base,
                                                 const std::vector<double>& deficit) const {
  std::vector<glm::dvec3> areaNormal(base.size(), glm::dvec3(0.0));
  for (size_t k = 0; k < triangles_.size(); ++k) {
    if (deficit[k] <= 0.0) continue;
    for (const glm::uvec3& c : triangles_[k]) {
      const glm::dvec3 a = glm::cross(base[c.y] - base[c.x], base[c.z] - base[c.x]);
      areaNormal[c.x] += a;
      areaNormal[c.y] += a;
      areaNormal[c.z] += a;
    }
  }
  return areaNormal;
}

void VolumeGuard::spread(const std::vector<bool>& fixed, int rings, std::vector<double>& g) const {
  std::vector<double> next(g.size());
  for (int r = 0; r < rings; ++r) {
    for (size_t v = 0; v < g.size(); ++v) {
      const uint32_t count = neighbours_.size(v);
      if (fixed[v] || count == 0) {
        next[v] = g[v];
        continue;
      }
      double sum = 0.0;
      for (uint32_t k = neighbours_.offsets[v]; k < neighbours_.offsets[v + 1]; ++k)
        sum += g[neighbours_.ids[k]];
      next[v] = sum / count;
    }
    g.swap(next);
  }
}

void VolumeGuard::moveTowards(size_t k, double target, const std::vector<glm::dvec3>& move,
                              std::vector<glm::dvec3>& positions) const {
  const std::vector<glm::uvec3>& tris = triangles_[k];
  const std::vector<glm::dvec3> start = positions;
  // V(t) is a cubic, increasing near t = 0 for moves along the normals.
  auto volumeAt = [&](double t) {
    for (const glm::uvec3& c : tris)
      for (uint32_t v : {c.x, c.y, c.z})
        positions[v] = start[v] + t * move[v];
    return signedVolume(tris, positions);
  };
  solveMonotone(volumeAt, 0.0, signedVolume(tris, start), 1.0, volumeAt(1.0), target);
}

void VolumeGuard::checkSizes(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                             const std::vector<glm::dvec3>& positions) const {
  const size_t n = positions.size();
  if (base.size() != n || held.size() != n || n != component_.size())
    throw std::invalid_argument("VolumeGuard: one base position and flag per welded vertex");
}

std::vector<double> VolumeGuard::deficits(const std::vector<double>& targets,
                                          const std::vector<glm::dvec3>& positions) const {
  std::vector<double> deficit(triangles_.size());
  for (size_t k = 0; k < triangles_.size(); ++k)
    deficit[k] = targets[k] - signedVolume(triangles_[k], positions);
  return deficit;
}

void VolumeGuard::apply(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                        std::vector<glm::dvec3>& positions) const {
  checkSizes(base, held, positions);
  const std::vector<double> deficit = deficits(restVolume_, positions);
  if (!anyPositive(deficit)) return;
  const std::vector<glm::dvec3> areaNormal = areaNormals(base, deficit);
  std::vector<glm::dvec3> inward(positions.size(), glm::dvec3(0.0));  // r_v
  for (size_t v = 0; v < positions.size(); ++v) {
    const int k = component_[v];
    if (k < 0 || deficit[k] <= 0.0 || held[v]) continue;
    const double len = glm::length(areaNormal[v]);
    if (len == 0.0) continue;
    const glm::dvec3 u = areaNormal[v] / len;
    const double along = glm::dot(positions[v] - base[v], u);
    if (along < 0.0) inward[v] = -along * u;
  }
  for (size_t k = 0; k < triangles_.size(); ++k)
    if (deficit[k] > 0.0) moveTowards(k, restVolume_[k], inward, positions);
}

void VolumeGuard::bulge(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                        int rings, std::vector<glm::dvec3>& positions) const {
  checkSizes(base, held, positions);
  std::vector<double> target = restVolume_;  // the correction takes no volume the base keeps
  for (size_t k = 0; k < triangles_.size(); ++k)
    target[k] = std::min(target[k], signedVolume(triangles_[k], base));
  const std::vector<double> deficit = deficits(target, positions);
  if (rings <= 0 || !anyPositive(deficit)) return;
  const size_t n = positions.size();
  if (neighbours_.vertexCount() != n)
    throw std::invalid_argument("VolumeGuard::bulge: the mesh has no one-rings to bulge over");
  const std::vector<glm::dvec3> areaNormal = areaNormals(base, deficit);
  // g: 1 on the contact vertices, spread `rings` Jacobi rounds of one-ring means over the rest,
  // so it falls smoothly to 0 `rings` rings out.
  std::vector<double> g(n, 0.0);
  for (size_t v = 0; v < n; ++v)
    if (held[v] && component_[v] >= 0 && deficit[component_[v]] > 0.0) g[v] = 1.0;
  spread(held, rings, g);
  std::vector<glm::dvec3> out(n, glm::dvec3(0.0));  // g_v n_v, then b_v
  std::vector<double> contactLoss(triangles_.size(), 0.0), gain(triangles_.size(), 0.0);
  for (size_t v = 0; v < n; ++v) {
    const int k = component_[v];
    if (k < 0 || deficit[k] <= 0.0) continue;
    if (held[v]) {
      contactLoss[k] -= glm::dot(positions[v] - base[v], areaNormal[v]) / 6.0;
      continue;
    }
    const double len = glm::length(areaNormal[v]);
    if (len == 0.0 || g[v] == 0.0) continue;
    out[v] = g[v] * areaNormal[v] / len;
    gain[k] += g[v] * len / 6.0;
  }
  for (size_t v = 0; v < n; ++v) {
    const int k = component_[v];
    if (k >= 0 && contactLoss[k] > 0.0 && gain[k] > 0.0) out[v] *= 2.0 * contactLoss[k] / gain[k];
  }
  for (size_t k = 0; k < triangles_.size(); ++k)
    if (deficit[k] > 0.0 && contactLoss[k] > 0.0 && gain[k] > 0.0)
      moveTowards(k, target[k], out, positions);
}

void VolumeGuard::keep(const std::vector<glm::dvec3>& before, const std::vector<glm::dvec3>& base,
                       const std::vector<bool>& held, int rings,
                       std::vector<glm::dvec3>& positions) const {
  checkSizes(before, held, positions);
  std::vector<double> target(triangles_.size());
  for (size_t k = 0; k < triangles_.size(); ++k)
    target[k] = signedVolume(triangles_[k], before);
  const std::vector<double> deficit = deficits(target, positions);
  if (!anyPositive(deficit)) return;
  const size_t n = positions.size();
  if (base.size() != n || neighbours_.vertexCount() != n)
    throw std::invalid_argument("VolumeGuard::keep: one base position per welded vertex");
  const std::vector<glm::dvec3> areaNormal = areaNormals(base, deficit);
  std::vector<double> moved(triangles_.size(), 0.0);
  std::vector<size_t> count(triangles_.size(), 0);
  // g: 1 on the moved vertices, spread `rings` Jacobi rounds over the free skin around them.
  std::vector<double> g(n, 0.0);
  std::vector<bool> source(n);
  for (size_t v = 0; v < n; ++v) {
    const int k = component_[v];
    if (k < 0 || deficit[k] <= 0.0 || positions[v] == before[v]) continue;
    g[v] = 1.0;
    source[v] = true;
    moved[k] += glm::length(positions[v] - before[v]);
    ++count[k];
  }
  spread(source, rings, g);
  std::vector<glm::dvec3> out(n, glm::dvec3(0.0));
  for (size_t v = 0; v < n; ++v) {
    const int k = component_[v];
    const double len = glm::length(areaNormal[v]);
    if (k < 0 || deficit[k] <= 0.0 || held[v] || count[k] == 0 || len == 0.0) continue;
    out[v] = (g[v] * moved[k] / static_cast<double>(count[k]) / len) * areaNormal[v];
  }
  for (size_t k = 0; k < triangles_.size(); ++k)
    if (deficit[k] > 0.0 && count[k] > 0) moveTowards(k, target[k], out, positions);
}

}  // namespace isoskin
