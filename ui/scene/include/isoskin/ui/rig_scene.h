#pragma once
// SceneInput from core: skinned meshes by method, the skeleton, and, when the fields exist, the
// bones' culling slabs and culled vertices, HRBF samples and iso-surfaces, carried rigidly by
// their joints to the pose. Corrections are added with setCorrections (scene_input.h).

#include <string>
#include <utility>
#include <vector>

#include "isoskin/fields/bone_field.h"
#include "isoskin/fields/bone_samples.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"
#include "isoskin/ui/scene_input.h"

namespace isoskin::ui {

/// The positions of `method` ("lbs", "dqs": makeBaseDeformer) at `pose`.
std::vector<glm::vec3> skinnedPositions(const Rig& rig, const Pose& pose,
                                        const std::string& method);

/// What the fields add to the scene, all in the model's rest frame: computed once per
/// (re-)fit or bake, posed by makeRigScene for every frame.
struct RigFields {
  std::vector<isoskin::BoneSamples> samples;  // selectSamples: centres, culled vertices, caps
  double h = 0.05;                            // the culling parameter the samples used
  struct Surface {
    int joint = -1;
    TriangleMesh mesh;  // f = 1/2, model rest frame
  };
  std::vector<Surface> surfaces;  // empty until baked
};

/// The samples of `rig` under `params` (warnings appended) and no surfaces.
RigFields makeRigFields(const Rig& rig, const SamplingParams& params,
                        std::vector<std::string>& warnings);
/// Replaces fields.surfaces with the iso-surface f = 1/2 of every baked bone.
void addIsoSurfaces(RigFields& fields, const BakedFields& baked);

/// The scene of `rig` at `pose`: one MeshInstance per entry of `meshes` (label, positions),
/// the posed skeleton, one BoneInfo per bone of computeBones and the camera hints from the rest
/// pose's bounding box (looking along its thinnest axis). With `fields`: per bone the kept
/// slab and the culled vertices (every file vertex of a culled welded vertex), the samples and
/// the surfaces, each carried by its joint's skinning matrix.
SceneInput makeRigScene(const Rig& rig, const Pose& pose, std::vector<MeshInstance> meshes,
                        const RigFields* fields = nullptr);

}  // namespace isoskin::ui
