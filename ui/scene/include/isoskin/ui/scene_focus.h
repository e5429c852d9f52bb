#pragma once
// A close view of one region of a scene (isoskin-cli render --focus, --view): the scene cut down
// to the skin around a joint, and the camera turned about the model's up axis. Plain data, no
// VTK: the scene (scene.h) frames whatever it is given.

#include <string>
#include <vector>

#include "isoskin/rig/rig.h"
#include "isoskin/ui/scene_input.h"

namespace isoskin::ui {

/// The vertices of the skin around joint `joint` of `rig`, on `positions` (posed, model frame,
/// one per vertex): those with a quarter of their weight or more on the joint, its parent or its
/// children, within the distance from the joint to its parent (or, for a root, to its farthest
/// child) of the joint's posed position `at` (`jointPositions`: every joint's, posed). One flag
/// per vertex.
std::vector<bool> skinAroundJoint(const Rig& rig, const std::vector<glm::vec3>& positions,
                                  int joint, const glm::vec3& at,
                                  const std::vector<glm::vec3>& jointPositions);

/// `in` with only the triangles whose three corners are kept, and only the vertices they use
/// (every mesh, the correction magnitudes and stop reasons, the highlighted vertex re-indexed;
/// -1 when it is cut). The skeleton keeps the joints inside the kept skin's box (parents
/// re-indexed, -1 for one cut); the iso-surfaces, samples and culling are dropped, being of
/// the whole bones. Throws InputError naming `what` when no triangle is kept.
SceneInput cropScene(const SceneInput& in, const std::vector<bool>& keep, const std::string& what);

/// Turns the scene's view direction about its up vector by `azimuth` degrees (positive: the
/// camera moves to the viewer's right), then raises it by `elevation` degrees toward the up
/// vector (positive: seen from above). The up vector follows the tilt.
void turnView(SceneInput& in, double azimuth, double elevation);

}  // namespace isoskin::ui
