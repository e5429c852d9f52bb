#pragma once
// Two sheets of skin for the tests of the stages that part crossing skin. Sheet A: a triangle in
// the plane z = 0 (vertices 0..2, normal +z). Sheet B: a steep triangle above its middle
// (vertices 3..5) whose lowest corner, vertex 3, is 0.05 above A at rest.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin::test {

inline std::vector<glm::dvec3> twoSheetsRest() {
  return {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 0.05}, {0.2, 0, 1}, {-0.2, 0.1, 1}};
}

/// The rest mesh: positions and triangles (no one-rings).
inline RestMesh twoSheets() {
  RestMesh m;
  for (const glm::dvec3& p : twoSheetsRest())
    m.positions.push_back(glm::vec3(p));
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

}  // namespace isoskin::test
