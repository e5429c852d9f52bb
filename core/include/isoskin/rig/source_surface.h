#pragma once
// What the source file says about the look of its skinned meshes, kept for export: normals,
// the first UV set, materials with their base colour texture, and the file's copyright.
// Nothing in the engine reads it; exporters write it back.

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

struct SourceMaterial {
  std::string name;
  glm::vec4 baseColor{1.0f};  // linear RGBA factor
  float metallic = 0.0f;
  float roughness = 1.0f;
  bool doubleSided = false;
  std::string image;      // bytes of the base colour texture (PNG or JPEG), or empty
  std::string imageMime;  // "image/png" or "image/jpeg"
};

struct SourceSurface {
  std::vector<glm::vec3>
      normals;                 // per file vertex, model frame, unit; empty when the file has none
  std::vector<glm::vec2> uvs;  // per file vertex, glTF's convention (v down); or empty
  std::vector<int> meshMaterial;  // per Rig::meshes entry: index into materials, or -1
  std::vector<SourceMaterial> materials;
  std::string copyright;  // the file's asset copyright, or empty
};

}  // namespace isoskin
