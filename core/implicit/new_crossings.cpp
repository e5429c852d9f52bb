#include "isoskin/implicit/new_crossings.h"

#include <algorithm>

namespace isoskin {

NewCrossings::NewCrossings(const RestMesh& mesh)
    : triangles_(mesh.triangles),
      restPairs_(intersectingTrianglePairs(mesh.positions, mesh.triangles, mesh.triangles)),
      bvh_(mesh.positions, mesh.triangles) {}

std::vector<TrianglePair> NewCrossings::find(const std::vector<glm::vec3>& now,
                                             const std::vector<bool>& tested) {
  bvh_.refit(triangleBoxes(now, triangles_));
  std::vector<TrianglePair> pairs = intersectingTrianglePairs(
      bvh_, now, triangles_, triangles_,
      tested.empty() ? std::vector<bool>(triangles_.size(), true) : tested);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                             [&](const TrianglePair& p) { return crossesAtRest(p); }),
              pairs.end());
  return pairs;
}

std::vector<TrianglePair> NewCrossings::findAmong(const std::vector<glm::vec3>& now,
                                                  const std::vector<uint32_t>& among) const {
  std::vector<glm::uvec3> triangles(among.size());
  for (size_t i = 0; i < among.size(); ++i)
    triangles[i] = triangles_[among[i]];
  std::vector<TrianglePair> pairs;
  for (const TrianglePair& p : intersectingTrianglePairs(now, triangles, triangles)) {
    const TrianglePair q{among[p.first], among[p.second]};
    if (!crossesAtRest(q)) pairs.push_back(q);
  }
  return pairs;
}

std::vector<TrianglePair> NewCrossings::stillCrossing(const std::vector<TrianglePair>& pairs,
                                                      const std::vector<glm::dvec3>& before,
                                                      const std::vector<glm::dvec3>& now) const {
  std::vector<TrianglePair> out;
  for (const TrianglePair& p : pairs) {
    const glm::uvec3& a = triangles_[p.first];
    const glm::uvec3& b = triangles_[p.second];
    const uint32_t corners[6] = {a.x, a.y, a.z, b.x, b.y, b.z};
    bool moved = false;
    for (const uint32_t w : corners)
      moved = moved || now[w] != before[w];
    auto at = [&](uint32_t w) { return glm::vec3(now[w]); };
    if (!moved || trianglesIntersect(at(a.x), at(a.y), at(a.z), at(b.x), at(b.y), at(b.z)))
      out.push_back(p);
  }
  return out;
}

}  // namespace isoskin
