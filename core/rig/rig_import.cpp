#include "isoskin/rig/rig_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "assimp_clips.h"
#include "assimp_scene.h"
#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/weights.h"
#include "source_surface_import.h"

// importRig's steps, in order: read the scene, pick the skinned meshes, place them in the model
// frame, collect the joints (bind matrices, nodes, hierarchy), collect the meshes (vertices,
// triangles, influences), bind the weights, repair them, report the influences, convert the
// clips, weld the seams and validate.

namespace isoskin {
namespace {

namespace fs = std::filesystem;

bool finiteVec(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The meshes that have bones and faces, in the file's order; the others are counted and
/// named in a warning. Refuses a scene without mesh or without a skinned one.
std::vector<unsigned> skinnedMeshes(const aiScene& scene, const std::string& path,
                                    ImportReport& report) {
  if (scene.mNumMeshes == 0) throw InputError(path, "the file has no mesh");
  std::vector<unsigned> skinned;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh->mNumBones > 0 && mesh->mNumFaces > 0) {
      skinned.push_back(m);
    } else {
      ++report.skippedMeshes;
      report.warnings.push_back("mesh '" + std::string(mesh->mName.C_Str()) +
                                "' has no skin and is left out");
    }
  }
  if (skinned.empty()) throw InputError(path, "the file has a mesh but no skin (no bone weights)");
  return skinned;
}

/// Per scene mesh, the transform from its vertices to the model frame: the identity for glTF
/// (its skinned vertices are in the model frame already), else the global transform of the
/// first node that instances it.
std::vector<glm::mat4> meshPlacements(const aiScene& scene, const std::vector<unsigned>& skinned,
                                      bool gltf) {
  std::vector<glm::mat4> meshToModel(scene.mNumMeshes, glm::mat4(1.0f));
  if (gltf) return meshToModel;
  for (unsigned m : skinned)
    if (const aiNode* meshNode = findMeshNode(scene.mRootNode, m))
      meshToModel[m] = nodeGlobal(meshNode);
  return meshToModel;
}

struct JointSource {
  const aiNode* node = nullptr;
  glm::mat4 inverseBind{1.0f};
};

/// The joints as the meshes name them: the union of all meshes' bones by name (first seen
/// first), each with its node and its inverse bind matrix in the model frame.
struct JointSources {
  std::vector<JointSource> joints;
  std::map<std::string, size_t> byName;  // bone name -> index in joints
};

/// Collects the joints of the skinned meshes. A bone named again in another mesh keeps the
/// first bind matrix (a warning when they differ). Refuses a NaN bind matrix and a bone that
/// names no node.
JointSources collectJointSources(const aiScene& scene, const std::vector<unsigned>& skinned,
                                 const std::vector<glm::mat4>& meshToModel, const std::string& path,
                                 ImportReport& report) {
  JointSources out;
  for (unsigned m : skinned) {
    const aiMesh* mesh = scene.mMeshes[m];
    const glm::mat4 modelToMesh = glm::inverse(meshToModel[m]);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const std::string name = bone->mName.C_Str();
      const glm::mat4 ibm = toGlm(bone->mOffsetMatrix) * modelToMesh;
      if (!isFinite(ibm)) throw InputError(path, "joint '" + name + "' has a NaN bind matrix");
      const auto found = out.byName.find(name);
      if (found != out.byName.end()) {
        const glm::mat4& other = out.joints[found->second].inverseBind;
        float diff = 0.0f;
        for (int c = 0; c < 4; ++c)
          diff = std::max(diff, glm::length(other[c] - ibm[c]));
        if (diff > 1e-3f * std::max(1.0f, glm::length(other[3])))
          report.warnings.push_back("joint '" + name +
                                    "' has different bind matrices in different meshes; the "
                                    "first is used");
        continue;
      }
      const aiNode* node = findJointNode(scene.mRootNode, bone->mName);
      if (node == nullptr)
        throw InputError(path, "joint '" + name + "' does not resolve to a node of the scene");
      out.byName[name] = out.joints.size();
      out.joints.push_back({node, ibm});
    }
  }
  return out;
}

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

struct Influence {
  uint32_t vertex, joint;
  float weight;
};

/// Appends the vertices (in the model frame) and triangles of scene mesh `m` to the rig, and
/// its entry to rig.meshes. Refuses a NaN or infinite position.
void appendMeshGeometry(const aiMesh& mesh, unsigned m, const glm::mat4& meshToModel,
                        const std::string& path, Rig& rig) {
  SourceMesh sm;
  sm.name = mesh.mName.length > 0 ? mesh.mName.C_Str() : "mesh_" + std::to_string(m);
  sm.firstVertex = static_cast<uint32_t>(rig.restPositions.size());
  sm.vertexCount = mesh.mNumVertices;
  sm.firstTriangle = static_cast<uint32_t>(rig.triangles.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    if (!finiteVec(mesh.mVertices[v]))
      throw InputError(path, "mesh '" + sm.name + "' vertex " + std::to_string(v) +
                                 " has a NaN or infinite position");
    const aiVector3D& p = mesh.mVertices[v];
    rig.restPositions.emplace_back(meshToModel * glm::vec4(p.x, p.y, p.z, 1.0f));
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    rig.triangles.emplace_back(sm.firstVertex + face.mIndices[0], sm.firstVertex + face.mIndices[1],
                               sm.firstVertex + face.mIndices[2]);
  }
  sm.triangleCount = static_cast<uint32_t>(rig.triangles.size()) - sm.firstTriangle;
  rig.meshes.push_back(sm);
}

/// Appends every influence of the mesh's bones, with rig vertex and joint indices (the mesh's
/// vertices start at `firstVertex`; `jointOf` maps a bone name to its rig joint). Refuses a NaN
/// or infinite weight and one on a vertex that does not exist.
void appendInfluences(const aiMesh& mesh, uint32_t firstVertex,
                      const std::map<std::string, int>& jointOf, const std::string& path,
                      std::vector<Influence>& influences) {
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone* bone = mesh.mBones[b];
    const uint32_t joint = static_cast<uint32_t>(jointOf.at(bone->mName.C_Str()));
    for (unsigned k = 0; k < bone->mNumWeights; ++k) {
      const aiVertexWeight& vw = bone->mWeights[k];
      if (!std::isfinite(vw.mWeight))
        throw InputError(
            path, "joint '" + std::string(bone->mName.C_Str()) + "' has a NaN or infinite weight");
      if (vw.mVertexId >= mesh.mNumVertices)
        throw InputError(path, "joint '" + std::string(bone->mName.C_Str()) +
                                   "' weights a vertex that does not exist");
      influences.push_back({firstVertex + vw.mVertexId, joint, vw.mWeight});
    }
  }
}

/// Vertices, triangles and influences of all skinned meshes, in the file's order, mesh by mesh.
std::vector<Influence> collectMeshes(const aiScene& scene, const std::vector<unsigned>& skinned,
                                     const std::vector<glm::mat4>& meshToModel,
                                     const std::map<std::string, int>& jointOf,
                                     const std::string& path, Rig& rig) {
  std::vector<Influence> influences;
  for (unsigned m : skinned) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const auto firstVertex = static_cast<uint32_t>(rig.restPositions.size());
    appendMeshGeometry(mesh, m, meshToModel[m], path, rig);
    appendInfluences(mesh, firstVertex, jointOf, path, influences);
  }
  return influences;
}

/// The influences as the rig's sparse weights (CSR by vertex, each vertex's influences in the
/// file's order), not yet normalised.
void bindWeights(std::vector<Influence> influences, Rig& rig) {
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
}

/// normaliseWeights, refusing a vertex left without weight; renormalised vertices are reported.
void repairWeights(Rig& rig, const std::string& path, ImportReport& report) {
  const WeightRepair repair = normaliseWeights(rig.weights);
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
}

/// Reports the most influences on a vertex, the vertices over four and the joints that carry
/// no vertex (warnings name up to six).
void reportInfluences(const Rig& rig, ImportReport& report) {
  const SparseWeights& w = rig.weights;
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
}

}  // namespace

Rig importRig(const std::string& path, ImportReport& report) {
  Assimp::Importer importer;
  const aiScene& scene = readScene(importer, path, report.warnings);
  const std::vector<unsigned> skinned = skinnedMeshes(scene, path, report);

  Rig rig;
  rig.sourcePath = path;
  rig.name = fs::path(path).stem().string();
  const std::vector<glm::mat4> meshToModel = meshPlacements(scene, skinned, isGltf(path));
  const JointSources sources = collectJointSources(scene, skinned, meshToModel, path, report);
  std::vector<int> newIndex;
  rig.joints = buildJoints(sources.joints, collectNodes(scene, sources.joints, rig), newIndex);
  std::map<std::string, int> jointOf;
  for (const auto& [name, source] : sources.byName)
    jointOf[name] = newIndex[source];

  bindWeights(collectMeshes(scene, skinned, meshToModel, jointOf, path, rig), rig);
  repairWeights(rig, path, report);
  reportInfluences(rig, report);

  size_t matched = 0;
  rig.clips = convertClips(scene, rig, path, report, matched);
  importSourceSurface(scene, path, skinned, meshToModel, rig, report.warnings);  // for export
  weldAndBuildMesh(rig, report.warnings);
  validateRig(rig, path);
  return rig;
}

std::vector<AnimationClip> importClips(const std::string& path, const Rig& rig,
                                       ImportReport& report) {
  Assimp::Importer importer;
  const aiScene& scene = readScene(importer, path, report.warnings);
  if (scene.mNumAnimations == 0) throw InputError(path, "the file has no animation");
  size_t matched = 0;
  std::vector<AnimationClip> clips = convertClips(scene, rig, path, report, matched);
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
