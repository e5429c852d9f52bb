#include "assimp_scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <assimp/config.h>
#include <assimp/postprocess.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_preflight.h"

namespace isoskin {

namespace fs = std::filesystem;

glm::mat4 toGlm(const aiMatrix4x4& m) {
  glm::mat4 r;
  for (unsigned row = 0; row < 4; ++row)
    for (unsigned col = 0; col < 4; ++col)
      r[col][row] = m[row][col];
  return r;
}

glm::mat4 nodeGlobal(const aiNode* n) {
  glm::mat4 g(1.0f);
  for (; n != nullptr; n = n->mParent)
    g = toGlm(n->mTransformation) * g;
  return g;
}

const aiNode* findMeshNode(const aiNode* n, unsigned mesh) {
  for (unsigned i = 0; i < n->mNumMeshes; ++i)
    if (n->mMeshes[i] == mesh) return n;
  for (unsigned c = 0; c < n->mNumChildren; ++c)
    if (const aiNode* found = findMeshNode(n->mChildren[c], mesh)) return found;
  return nullptr;
}

const aiNode* findJointNode(const aiNode* n, const aiString& name) {
  const aiNode* withMeshes = nullptr;
  std::vector<const aiNode*> stack{n};
  while (!stack.empty()) {
    const aiNode* c = stack.back();
    stack.pop_back();
    if (c->mName == name) {
      if (c->mNumMeshes == 0) return c;
      if (withMeshes == nullptr) withMeshes = c;
    }
    for (unsigned k = c->mNumChildren; k-- > 0;)
      stack.push_back(c->mChildren[k]);
  }
  return withMeshes;
}

bool isGltf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb";
}

const aiScene& readScene(Assimp::Importer& importer, const std::string& path,
                         std::vector<std::string>& warnings) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "no such file");
  if (!fs::is_regular_file(st)) throw InputError(path, "not a regular file");
  if (fs::file_size(path, ec) == 0) throw InputError(path, "the file is empty");
  if (isGltf(path)) preflightGltf(path, warnings);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_REMOVE_EMPTY_BONES, false);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // No JoinIdenticalVertices (we weld for topology ourselves and keep the file's vertices) and
  // no LimitBoneWeights (every influence is kept).
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    throw InputError(path, "cannot read the file (unreadable, truncated or not a model)" +
                               (why.empty() ? std::string() : ": " + why));
  }
  return *scene;
}

}  // namespace isoskin
