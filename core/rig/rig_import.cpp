#include "isoskin/rig/rig_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <unordered_map>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/gltf_preflight.h"
#include "isoskin/rig/gltf_samplers.h"
#include "isoskin/rig/weights.h"
#include "isoskin/rig/weld.h"
#include "source_surface_import.h"

namespace isoskin {
namespace {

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

/// The node a bone names. Files may give a mesh node the name of a bone (the Quaternius robot
/// does), so a node without meshes wins over one with meshes.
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

bool finiteVec(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finiteValue(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finiteValue(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

const aiScene* readScene(Assimp::Importer& importer, const std::string& path,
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
  return scene;
}

/// The clip name, unique within `taken`: the file's name, or "animation_<i>" when it has none.
std::string clipName(const aiAnimation& a, unsigned index, std::vector<std::string>& taken) {
  std::string base = a.mName.length > 0 ? a.mName.C_Str() : "animation_" + std::to_string(index);
  std::string name = base;
  for (int k = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++k)
    name = base + "_" + std::to_string(k);
  taken.push_back(name);
  return name;
}

template <class Key, class T, class Convert>
Track<T> convertKeys(const Key* keys, unsigned count, double tps, Convert convert,
                     const std::string& path, const std::string& clip) {
  Track<T> track;
  for (unsigned i = 0; i < count; ++i) {
    const float t = static_cast<float>(keys[i].mTime / tps);
    const T v = convert(keys[i].mValue);
    if (!std::isfinite(t) || !finiteValue(v))
      throw InputError(path, "clip '" + clip + "' has a NaN or infinite key");
    if (!track.times.empty() && t <= track.times.back()) {
      if (t < track.times.back()) continue;  // out of order: Assimp sorts, so this is noise
      track.values.back() = v;               // repeated time: the later key wins
      continue;
    }
    track.times.push_back(t);
    track.values.push_back(v);
  }
  return track;
}

/// True when every key of the channel equals its node's rest transform: such a channel changes
/// nothing and can be dropped without a word.
bool isStaticChannel(const aiScene& scene, const aiNodeAnim& ch) {
  const aiNode* node = findJointNode(scene.mRootNode, ch.mNodeName);
  if (node == nullptr) return false;
  aiVector3D scale, pos;
  aiQuaternion rot;
  node->mTransformation.Decompose(scale, rot, pos);
  const auto near = [](const aiVector3D& a, const aiVector3D& b) {
    return (a - b).Length() <= 1e-5f * std::max(1.0f, b.Length());
  };
  for (unsigned k = 0; k < ch.mNumPositionKeys; ++k)
    if (!near(ch.mPositionKeys[k].mValue, pos)) return false;
  for (unsigned k = 0; k < ch.mNumScalingKeys; ++k)
    if (!near(ch.mScalingKeys[k].mValue, scale)) return false;
  for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) {
    const aiQuaternion& q = ch.mRotationKeys[k].mValue;
    if (std::abs(q.w * rot.w + q.x * rot.x + q.y * rot.y + q.z * rot.z) < 1.0f - 1e-6f)
      return false;
  }
  return true;
}

std::vector<AnimationClip> convertClips(const aiScene& scene, const Rig& rig,
                                        const std::string& path, ImportReport& report,
                                        size_t& matchedChannels) {
  std::vector<AnimationClip> clips;
  std::vector<std::string> taken;
  for (const AnimationClip& c : rig.clips)
    taken.push_back(c.name);
  matchedChannels = 0;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& anim = *scene.mAnimations[a];
    const double tps = anim.mTicksPerSecond > 0.0 ? anim.mTicksPerSecond : 25.0;
    AnimationClip clip;
    clip.name = clipName(anim, a, taken);
    clip.duration = static_cast<float>(anim.mDuration / tps);
    std::vector<std::string> ignored;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
      const aiNodeAnim& na = *anim.mChannels[c];
      const int node = rig.findNode(na.mNodeName.C_Str());
      if (node < 0) {
        ++report.ignoredChannels;
        if (!isStaticChannel(scene, na)) ignored.emplace_back(na.mNodeName.C_Str());
        continue;
      }
      NodeChannel ch;
      ch.node = node;
      ch.translation = convertKeys<aiVectorKey, glm::vec3>(
          na.mPositionKeys, na.mNumPositionKeys, tps,
          [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); }, path, clip.name);
      ch.scale = convertKeys<aiVectorKey, glm::vec3>(
          na.mScalingKeys, na.mNumScalingKeys, tps,
          [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); }, path, clip.name);
      ch.rotation = convertKeys<aiQuatKey, glm::quat>(
          na.mRotationKeys, na.mNumRotationKeys, tps,
          [](const aiQuaternion& q) { return glm::normalize(glm::quat(q.w, q.x, q.y, q.z)); }, path,
          clip.name);
      for (const auto* tr : {&ch.translation.times, &ch.rotation.times, &ch.scale.times})
        if (!tr->empty()) clip.duration = std::max(clip.duration, tr->back());
      clip.channels.push_back(std::move(ch));
    }
    matchedChannels += clip.channels.size();
    if (!ignored.empty()) {
      std::string names;
      for (size_t i = 0; i < ignored.size() && i < 4; ++i)
        names += (i ? ", " : "") + ignored[i];
      if (ignored.size() > 4) names += ", ...";
      report.warnings.push_back(
          "clip '" + clip.name + "': " + std::to_string(ignored.size()) +
          " channel(s) move nodes that are not in the skin's hierarchy and are ignored (" + names +
          ")");
    }
    clips.push_back(std::move(clip));
  }
  if (isGltf(path)) applyGltfSamplers(path, rig, clips, report.warnings);  // modes, tangents
  return clips;
}

struct JointSource {
  const aiNode* node = nullptr;
  glm::mat4 inverseBind{1.0f};
};

/// The joints' nodes and all their ancestors, parents first (scene order), into rig.nodes.
/// Returns each scene node's index in rig.nodes.
std::unordered_map<const aiNode*, int> collectNodes(const aiScene& scene,
                                                    const std::vector<JointSource>& sources,
                                                    Rig& rig) {
  std::unordered_map<const aiNode*, int> index;
  for (const JointSource& s : sources)
    for (const aiNode* n = s.node; n != nullptr && !index.count(n); n = n->mParent)
      index[n] = -1;
  std::vector<const aiNode*> stack{scene.mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    const auto it = index.find(n);
    if (it == index.end()) continue;  // no joint below
    it->second = static_cast<int>(rig.nodes.size());
    Node node;
    node.name = n->mName.C_Str();
    node.parent = n->mParent != nullptr ? index.at(n->mParent) : -1;
    node.restLocal = Transform::fromMatrix(toGlm(n->mTransformation));
    rig.nodes.push_back(node);
    for (unsigned c = n->mNumChildren; c-- > 0;)
      stack.push_back(n->mChildren[c]);
  }
  return index;
}

/// Joints are the union of all meshes' bones, by name; a joint's parent is its nearest ancestor
/// node that is a joint. Parents come first; the file's order is kept where it allows.
std::vector<Joint> buildJoints(const std::vector<JointSource>& sources,
                               const std::unordered_map<const aiNode*, int>& nodeIndex,
                               std::vector<int>& newIndex) {
  std::unordered_map<const aiNode*, int> index;
  for (size_t j = 0; j < sources.size(); ++j)
    index[sources[j].node] = static_cast<int>(j);
  std::vector<Joint> joints(sources.size());
  std::vector<size_t> depth(sources.size(), 0);
  for (size_t j = 0; j < sources.size(); ++j) {
    Joint& joint = joints[j];
    joint.name = sources[j].node->mName.C_Str();
    joint.node = nodeIndex.at(sources[j].node);
    joint.inverseBind = sources[j].inverseBind;
    for (const aiNode* n = sources[j].node->mParent; n != nullptr; n = n->mParent) {
      const auto it = index.find(n);
      if (it == index.end()) continue;
      if (joint.parent < 0) joint.parent = it->second;
      ++depth[j];
    }
  }
  std::vector<size_t> order(joints.size());
  for (size_t j = 0; j < order.size(); ++j)
    order[j] = j;
  bool sorted = true;
  for (size_t j = 0; j < joints.size(); ++j)
    sorted = sorted && joints[j].parent < static_cast<int>(j);
  if (!sorted)
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return depth[a] < depth[b]; });
  newIndex.assign(order.size(), -1);
  for (size_t k = 0; k < order.size(); ++k)
    newIndex[order[k]] = static_cast<int>(k);
  std::vector<Joint> out;
  for (size_t k = 0; k < order.size(); ++k) {
    Joint j = joints[order[k]];
    if (j.parent >= 0) j.parent = newIndex[static_cast<size_t>(j.parent)];
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace

Rig importRig(const std::string& path, ImportReport& report) {
  Assimp::Importer importer;
  const aiScene* scene = readScene(importer, path, report.warnings);
  if (scene->mNumMeshes == 0) throw InputError(path, "the file has no mesh");

  const bool gltf = isGltf(path);
  std::vector<unsigned> skinned;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mNumBones > 0 && mesh->mNumFaces > 0) {
      skinned.push_back(m);
    } else {
      ++report.skippedMeshes;
      report.warnings.push_back("mesh '" + std::string(mesh->mName.C_Str()) +
                                "' has no skin and is left out");
    }
  }
  if (skinned.empty()) throw InputError(path, "the file has a mesh but no skin (no bone weights)");

  Rig rig;
  rig.sourcePath = path;
  rig.name = fs::path(path).stem().string();

  // Joints, with inverse bind matrices in the model frame.
  std::vector<JointSource> sources;
  std::map<std::string, size_t> jointByName;
  std::vector<glm::mat4> meshToModel(scene->mNumMeshes, glm::mat4(1.0f));
  for (unsigned m : skinned) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!gltf) {
      const aiNode* meshNode = findMeshNode(scene->mRootNode, m);
      if (meshNode != nullptr) meshToModel[m] = nodeGlobal(meshNode);
    }
    const glm::mat4 modelToMesh = glm::inverse(meshToModel[m]);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const std::string name = bone->mName.C_Str();
      const glm::mat4 ibm = toGlm(bone->mOffsetMatrix) * modelToMesh;
      if (!isFinite(ibm)) throw InputError(path, "joint '" + name + "' has a NaN bind matrix");
      const auto found = jointByName.find(name);
      if (found != jointByName.end()) {
        const glm::mat4& other = sources[found->second].inverseBind;
        float diff = 0.0f;
        for (int c = 0; c < 4; ++c)
          diff = std::max(diff, glm::length(other[c] - ibm[c]));
        if (diff > 1e-3f * std::max(1.0f, glm::length(other[3])))
          report.warnings.push_back("joint '" + name +
                                    "' has different bind matrices in different meshes; the "
                                    "first is used");
        continue;
      }
      const aiNode* node = findJointNode(scene->mRootNode, bone->mName);
      if (node == nullptr)
        throw InputError(path, "joint '" + name + "' does not resolve to a node of the scene");
      jointByName[name] = sources.size();
      sources.push_back({node, ibm});
    }
  }
  std::vector<int> newIndex;
  rig.joints = buildJoints(sources, collectNodes(*scene, sources, rig), newIndex);

  // Vertices, triangles and weights of all skinned meshes, in the file's order.
  struct Influence {
    uint32_t vertex, joint;
    float weight;
  };
  std::vector<Influence> influences;
  for (unsigned m : skinned) {
    const aiMesh* mesh = scene->mMeshes[m];
    SourceMesh sm;
    sm.name = mesh->mName.length > 0 ? mesh->mName.C_Str() : "mesh_" + std::to_string(m);
    sm.firstVertex = static_cast<uint32_t>(rig.restPositions.size());
    sm.vertexCount = mesh->mNumVertices;
    sm.firstTriangle = static_cast<uint32_t>(rig.triangles.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      if (!finiteVec(mesh->mVertices[v]))
        throw InputError(path, "mesh '" + sm.name + "' vertex " + std::to_string(v) +
                                   " has a NaN or infinite position");
      const aiVector3D& p = mesh->mVertices[v];
      rig.restPositions.emplace_back(meshToModel[m] * glm::vec4(p.x, p.y, p.z, 1.0f));
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      rig.triangles.emplace_back(sm.firstVertex + face.mIndices[0],
                                 sm.firstVertex + face.mIndices[1],
                                 sm.firstVertex + face.mIndices[2]);
    }
    sm.triangleCount = static_cast<uint32_t>(rig.triangles.size()) - sm.firstTriangle;
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const uint32_t joint = static_cast<uint32_t>(newIndex[jointByName.at(bone->mName.C_Str())]);
      for (unsigned k = 0; k < bone->mNumWeights; ++k) {
        const aiVertexWeight& vw = bone->mWeights[k];
        if (!std::isfinite(vw.mWeight))
          throw InputError(path, "joint '" + std::string(bone->mName.C_Str()) +
                                     "' has a NaN or infinite weight");
        if (vw.mVertexId >= mesh->mNumVertices)
          throw InputError(path, "joint '" + std::string(bone->mName.C_Str()) +
                                     "' weights a vertex that does not exist");
        influences.push_back({sm.firstVertex + vw.mVertexId, joint, vw.mWeight});
      }
    }
    rig.meshes.push_back(sm);
  }
  std::stable_sort(influences.begin(), influences.end(),
                   [](const Influence& a, const Influence& b) { return a.vertex < b.vertex; });
  SparseWeights& w = rig.weights;
  w.offsets.assign(rig.vertexCount() + 1, 0);
  for (const Influence& in : influences) {
    ++w.offsets[in.vertex + 1];
    w.joints.push_back(in.joint);
    w.weights.push_back(in.weight);
  }
  for (size_t v = 0; v < rig.vertexCount(); ++v)
    w.offsets[v + 1] += w.offsets[v];

  const WeightRepair repair = normaliseWeights(w);
  if (repair.verticesWithoutWeight > 0)
    throw InputError(path, std::to_string(repair.verticesWithoutWeight) +
                               " vertices have no skin weight (the first is vertex " +
                               std::to_string(repair.firstVertexWithoutWeight) + ")");
  report.renormalisedVertices = repair.renormalised;
  report.lowestWeightSum = repair.lowestSum;
  if (repair.renormalised > 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%zu vertices had weights that did not sum to 1 (lowest sum %.3f); renormalised",
                  repair.renormalised, static_cast<double>(repair.lowestSum));
    report.warnings.emplace_back(buf);
  }
  std::vector<size_t> perJoint(rig.joints.size(), 0);
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    const size_t n = w.influenceCount(v);
    report.maxInfluences = std::max(report.maxInfluences, n);
    if (n > 4) ++report.verticesOverFourInfluences;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      ++perJoint[w.joints[k]];
  }
  if (report.verticesOverFourInfluences > 0)
    report.warnings.push_back(std::to_string(report.verticesOverFourInfluences) +
                              " vertices have more than 4 influences (up to " +
                              std::to_string(report.maxInfluences) + "); all are used");
  std::string idle;
  for (size_t j = 0; j < rig.joints.size(); ++j)
    if (perJoint[j] == 0) {
      if (report.jointsWithoutVertices++ < 6)
        idle += (idle.empty() ? "" : ", ") + rig.joints[j].name;
    }
  if (report.jointsWithoutVertices > 6) idle += ", ...";
  if (report.jointsWithoutVertices > 0)
    report.warnings.push_back(std::to_string(report.jointsWithoutVertices) +
                              " joint(s) carry no vertex and get no field: " + idle);

  size_t matched = 0;
  rig.clips = convertClips(*scene, rig, path, report, matched);
  importSourceSurface(*scene, path, skinned, meshToModel, rig, report.warnings);  // for export
  rig.welding = weldByPosition(rig.restPositions, 1e-6f * rig.boundingDiagonal());
  validateRig(rig, path);
  return rig;
}

std::vector<AnimationClip> importClips(const std::string& path, const Rig& rig,
                                       ImportReport& report) {
  Assimp::Importer importer;
  const aiScene* scene = readScene(importer, path, report.warnings);
  if (scene->mNumAnimations == 0) throw InputError(path, "the file has no animation");
  size_t matched = 0;
  std::vector<AnimationClip> clips = convertClips(*scene, rig, path, report, matched);
  if (matched == 0)
    throw InputError(path, "no animation channel names a joint or an ancestor of one in " +
                               (rig.sourcePath.empty() ? rig.name : rig.sourcePath));
  return clips;
}

Rig loadRig(const std::string& model, const std::vector<std::string>& animFiles,
            ImportReport& report) {
  Rig rig = model == "default" ? makeArmRig() : importRig(model, report);
  for (const std::string& file : animFiles) {
    std::vector<AnimationClip> clips = importClips(file, rig, report);
    for (AnimationClip& c : clips)
      rig.clips.push_back(std::move(c));
  }
  return rig;
}

}  // namespace isoskin
