#pragma once
// Iso-surfaces of baked fields (DESIGN.md "Baking"), for the GUI and for export.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/fields/bone_field.h"

namespace isoskin {

/// A triangle mesh: positions in the model rest frame, counter-clockwise triangles facing out.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

/// The surface f = `iso` of one bone's field from openvdb::tools::volumeToMesh (quads split
/// into triangles). volumeToMesh treats values below the iso value as inside, and f is above
/// it inside, so the winding is reversed to face outward. Empty when the field is.
TriangleMesh isoSurface(const BoneField& field, double iso = 0.5);

/// Writes meshes as one OBJ, an object ("o NAME") per mesh, through a temporary file.
void writeObj(const std::string& path, const std::vector<std::string>& names,
              const std::vector<TriangleMesh>& meshes);

}  // namespace isoskin
