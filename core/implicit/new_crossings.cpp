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
                             [&](const TrianglePair& p) {
                               return std::binary_search(restPairs_.begin(), restPairs_.end(), p);
                             }),
              pairs.end());
  return pairs;
}

}  // namespace isoskin
