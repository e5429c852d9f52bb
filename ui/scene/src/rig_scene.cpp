#include "isoskin/ui/rig_scene.h"

#include <algorithm>
#include <memory>

#include "isoskin/fields/bones.h"
#include "isoskin/fields/iso_surface.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin::ui {

std::vector<glm::vec3> skinnedPositions(const Rig& rig, const Pose& pose,
                                        const std::string& method) {
  std::vector<glm::vec3> out;
  makeBaseDeformer(rig, method)->deform(pose, out);
  return out;
}

RigFields makeRigFields(const Rig& rig, const SamplingParams& params,
                        std::vector<std::string>& warnings) {
  RigFields fields;
  fields.samples = selectSamples(rig, params, warnings);
  fields.h = params.h;
  return fields;
}

void addIsoSurfaces(RigFields& fields, const BakedFields& baked) {
  fields.surfaces.clear();
  for (const BoneField& bone : baked.bones) {
    if (bone.empty()) continue;
    fields.surfaces.push_back({bone.info().joint, isoSurface(bone, 0.5)});
  }
}

namespace {

// Looks along the rest pose's thinnest axis: +x (shoulder left of the wrist for the arm),
// -z (a glTF character's front), -y (a z-up model from above is rare: side view, z up).
void chooseView(const Rig& rig, SceneInput& scene) {
  glm::vec3 lo(0.0f), hi(0.0f);
  if (!rig.restPositions.empty()) lo = hi = rig.restPositions.front();
  for (const glm::vec3& p : rig.restPositions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 e = hi - lo;
  if (e.x <= e.y && e.x <= e.z) {
    scene.viewDirection = {1, 0, 0};
    scene.viewUp = {0, 1, 0};
  } else if (e.z <= e.y) {
    scene.viewDirection = {0, 0, -1};
    scene.viewUp = {0, 1, 0};
  } else {
    scene.viewDirection = {0, 1, 0};
    scene.viewUp = {0, 0, 1};
  }
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

void addFields(const Rig& rig, const std::vector<glm::mat4>& skinning, const RigFields& fields,
               const std::vector<int>& boneOfJoint, SceneInput& scene) {
  auto boneOf = [&](int joint) {
    return joint >= 0 && static_cast<size_t>(joint) < boneOfJoint.size()
               ? boneOfJoint[static_cast<size_t>(joint)]
               : -1;
  };
  // Welded id -> file vertices.
  std::vector<std::vector<uint32_t>> fileVertices(rig.welding.weldedCount);
  for (size_t v = 0; v < rig.vertexCount() && v < rig.welding.toWelded.size(); ++v)
    if (rig.welding.toWelded[v] < fileVertices.size())
      fileVertices[rig.welding.toWelded[v]].push_back(static_cast<uint32_t>(v));

  for (const isoskin::BoneSamples& s : fields.samples) {
    const int joint = s.bone.joint;
    const int bone = boneOf(joint);
    if (bone < 0) continue;
    const glm::mat4& m = skinning[static_cast<size_t>(joint)];
    const int parent = rig.joints[static_cast<size_t>(joint)].parent;
    // An end is culled where another field's bone meets this one (as selectSamples does).
    auto hasField = [&](int j) {
      return j >= 0 &&
             std::any_of(fields.samples.begin(), fields.samples.end(),
                         [j](const isoskin::BoneSamples& o) { return o.bone.joint == j; });
    };
    BoneCulling c;
    c.bone = bone;
    c.start = apply(m, s.bone.start);
    c.end = apply(m, s.bone.end);
    const float h = static_cast<float>(fields.h);
    c.tStart = !s.cullingSkipped && hasField(parent) ? h : 0.0f;
    c.tEnd = !s.cullingSkipped && hasField(s.bone.child) ? 1.0f - h : 1.0f;
    c.radius = static_cast<float>(s.farthest);
    for (uint32_t id : s.culled)
      if (id < fileVertices.size())
        c.culledVertices.insert(c.culledVertices.end(), fileVertices[id].begin(),
                                fileVertices[id].end());
    scene.culling.push_back(std::move(c));

    BoneSamples samples;
    samples.bone = bone;
    samples.transform = m;
    for (const glm::dvec3& p : s.points)
      samples.points.emplace_back(p);
    for (const glm::dvec3& n : s.normals)
      samples.normals.emplace_back(n);
    scene.samples.push_back(std::move(samples));
  }
  for (const RigFields::Surface& s : fields.surfaces) {
    const int bone = boneOf(s.joint);
    if (bone < 0) continue;
    scene.isoSurfaces.push_back({bone, s.mesh, skinning[static_cast<size_t>(s.joint)]});
  }
}

}  // namespace

SceneInput makeRigScene(const Rig& rig, const Pose& pose, std::vector<MeshInstance> meshes,
                        const RigFields* fields) {
  SceneInput scene;
  scene.triangles = rig.triangles;
  scene.meshes = std::move(meshes);
  chooseView(rig, scene);

  const std::vector<glm::mat4> global = globalTransforms(rig, pose);
  const std::vector<glm::mat4> skinning = skinningMatrices(rig, pose);
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    scene.skeleton.names.push_back(rig.joints[j].name);
    scene.skeleton.positions.emplace_back(global[j][3]);
    scene.skeleton.parents.push_back(rig.joints[j].parent);
  }

  const std::vector<Bone> bones = computeBones(rig);
  std::vector<int> boneOfJoint(rig.joints.size(), -1);
  for (size_t b = 0; b < bones.size(); ++b) {
    boneOfJoint[static_cast<size_t>(bones[b].joint)] = static_cast<int>(b);
    const glm::mat4& m = skinning[static_cast<size_t>(bones[b].joint)];
    scene.bones.push_back({rig.joints[static_cast<size_t>(bones[b].joint)].name, bones[b].joint,
                           apply(m, bones[b].start), apply(m, bones[b].end)});
  }
  if (fields != nullptr) addFields(rig, skinning, *fields, boneOfJoint, scene);
  return scene;
}

}  // namespace isoskin::ui
