#include "source_surface_import.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <assimp/commonMetaData.h>
#include <assimp/material.h>

namespace isoskin {
namespace {

namespace fs = std::filesystem;

/// The MIME type of PNG or JPEG bytes, or "" for anything else.
std::string imageMime(const std::string& bytes) {
  if (bytes.size() > 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0)
    return "image/png";
  if (bytes.size() > 3 && std::memcmp(bytes.data(), "\xFF\xD8\xFF", 3) == 0) return "image/jpeg";
  return {};
}

/// The base colour texture's bytes: embedded ("*N" or by file name) or a file beside `path`.
std::string textureBytes(const aiScene& scene, const aiMaterial& m, const std::string& path) {
  aiString file;
  if (m.GetTexture(aiTextureType_BASE_COLOR, 0, &file) != AI_SUCCESS &&
      m.GetTexture(aiTextureType_DIFFUSE, 0, &file) != AI_SUCCESS)
    return {};
  if (const aiTexture* t = scene.GetEmbeddedTexture(file.C_Str()))
    return t->mHeight == 0 ? std::string(reinterpret_cast<const char*>(t->pcData), t->mWidth)
                           : std::string();  // raw texels: not carried
  const std::string name = file.C_Str();
  for (const fs::path& p : {fs::path(path).parent_path() / name,
                            fs::path(path).parent_path() / fs::path(name).filename()}) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) continue;
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  return {};
}

SourceMaterial convertMaterial(const aiScene& scene, const aiMaterial& m, const std::string& path,
                               std::vector<std::string>& warnings) {
  SourceMaterial out;
  out.name = m.GetName().C_Str();
  aiColor4D c;
  if (m.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
      m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
    out.baseColor = glm::clamp(glm::vec4(c.r, c.g, c.b, c.a), 0.0f, 1.0f);
  float f;
  if (m.Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS) out.metallic = glm::clamp(f, 0.0f, 1.0f);
  if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS) out.roughness = glm::clamp(f, 0.0f, 1.0f);
  int two = 0;
  if (m.Get(AI_MATKEY_TWOSIDED, two) == AI_SUCCESS) out.doubleSided = two != 0;
  aiString file;
  const bool hasTexture = m.GetTexture(aiTextureType_BASE_COLOR, 0, &file) == AI_SUCCESS ||
                          m.GetTexture(aiTextureType_DIFFUSE, 0, &file) == AI_SUCCESS;
  if (hasTexture) {
    out.image = textureBytes(scene, m, path);
    out.imageMime = imageMime(out.image);
    if (out.imageMime.empty()) {
      warnings.push_back("material '" + out.name + "': its texture '" + file.C_Str() +
                         "' is missing or not PNG/JPEG and is not exported");
      out.image.clear();
    }
  }
  return out;
}

}  // namespace

void importSourceSurface(const aiScene& scene, const std::string& path,
                         const std::vector<unsigned>& skinned,
                         const std::vector<glm::mat4>& meshToModel, Rig& rig,
                         std::vector<std::string>& warnings) {
  SourceSurface& s = rig.surface;
  bool allNormals = true, allUvs = true;
  for (unsigned m : skinned) {
    allNormals = allNormals && scene.mMeshes[m]->HasNormals();
    allUvs = allUvs && scene.mMeshes[m]->HasTextureCoords(0);
  }
  std::map<unsigned, int> materialIndex;
  for (unsigned m : skinned) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const glm::mat3 normalToModel = glm::transpose(glm::inverse(glm::mat3(meshToModel[m])));
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      if (allNormals) {
        const aiVector3D& n = mesh.mNormals[v];
        const glm::vec3 nm = normalToModel * glm::vec3(n.x, n.y, n.z);
        const float len = glm::length(nm);
        s.normals.push_back(std::isfinite(len) && len > 0.0f ? nm / len : glm::vec3(0, 0, 1));
      }
      if (allUvs) {  // Assimp's v is up; glTF's is down
        const aiVector3D& t = mesh.mTextureCoords[0][v];
        s.uvs.emplace_back(std::isfinite(t.x) ? t.x : 0.0f, std::isfinite(t.y) ? 1.0f - t.y : 0.0f);
      }
    }
    int index = -1;
    if (mesh.mMaterialIndex < scene.mNumMaterials) {
      const auto [it, added] = materialIndex.emplace(mesh.mMaterialIndex, int(s.materials.size()));
      if (added)
        s.materials.push_back(
            convertMaterial(scene, *scene.mMaterials[mesh.mMaterialIndex], path, warnings));
      index = it->second;
    }
    s.meshMaterial.push_back(index);
  }
  aiString copyright;
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(AI_METADATA_SOURCE_COPYRIGHT, copyright) &&
      copyright.length > 0)
    s.copyright = copyright.C_Str();
}

}  // namespace isoskin
