#include "isoskin/fields/iso_surface.h"

#include <openvdb/tools/VolumeToMesh.h>

#include "bone_field_grids.h"
#include "isoskin/io/atomic_file.h"

namespace isoskin {

TriangleMesh isoSurface(const BoneField& field, double iso) {
  TriangleMesh mesh;
  if (field.empty()) return mesh;
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*field.grids()->value, points, triangles, quads, iso);
  mesh.positions.reserve(points.size());
  for (const openvdb::Vec3s& p : points)
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
  mesh.triangles.reserve(triangles.size() + 2 * quads.size());
  for (const openvdb::Vec3I& t : triangles)
    mesh.triangles.emplace_back(t[0], t[2], t[1]);
  for (const openvdb::Vec4I& q : quads) {
    mesh.triangles.emplace_back(q[0], q[2], q[1]);
    mesh.triangles.emplace_back(q[0], q[3], q[2]);
  }
  return mesh;
}

void writeObj(const std::string& path, const std::vector<std::string>& names,
              const std::vector<TriangleMesh>& meshes) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.precision(9);
  size_t base = 1;  // OBJ indices are 1-based and global
  for (size_t m = 0; m < meshes.size(); ++m) {
    out << "o " << (m < names.size() ? names[m] : "mesh" + std::to_string(m)) << "\n";
    for (const glm::vec3& p : meshes[m].positions)
      out << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n";
    for (const glm::uvec3& t : meshes[m].triangles)
      out << "f " << base + t.x << ' ' << base + t.y << ' ' << base + t.z << "\n";
    base += meshes[m].positions.size();
  }
  file.commit();
}

}  // namespace isoskin
