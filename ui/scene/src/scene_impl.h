#pragma once
// Private to the scene (ui/scene/src): the state behind Scene, shared by its sources: scene.cpp
// (input, layers, rebuild, attach), scene_camera.cpp (framing and picking) and the layer
// builders (scene_rig_layers.cpp, scene_field_layers.cpp, scene_correction_layers.cpp).

#include <array>
#include <limits>
#include <vector>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "isoskin/ui/scene.h"

namespace isoskin::ui {

/// An axis-aligned box in model units (invalid while empty).
struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool valid() const { return lo.x <= hi.x; }
  float diagonal() const { return valid() ? glm::distance(lo, hi) : 1.0f; }
  void toVtk(double b[6], float margin) const {
    for (int i = 0; i < 3; ++i) {
      b[2 * i] = valid() ? lo[i] - margin : -1.0;
      b[2 * i + 1] = valid() ? hi[i] + margin : 1.0;
    }
  }
};

/// The perspective camera's vertical view angle (degrees).
constexpr double kViewAngle = 30.0;

struct Scene::Impl {
  SceneInput in;
  LayerSet layers = LayerSet::defaults();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> overlay;  // layer 1: the skeleton and the highlight, never hidden
  vtkRenderWindow* window = nullptr;
  std::array<std::vector<vtkSmartPointer<vtkProp>>, kLayerCount> props;
  // The corrected mesh (SceneInput::correctedMesh): shown with the mesh or the correction layer,
  // and where it is drawn (its side-by-side shift).
  vtkSmartPointer<vtkActor> primary;
  vtkSmartPointer<vtkActor> primaryCorrection;  // the same surface coloured by magnitude
  glm::vec3 primaryOffset{0.0f};
  Box box;
  float diag = 1.0f;
  size_t correctedIndex() const {
    return in.correctedMesh < in.meshes.size() ? in.correctedMesh : 0;
  }
  const std::vector<glm::vec3>& correctedPositions() const {
    return in.meshes[correctedIndex()].positions;
  }

  Impl();

  void add(Layer layer, vtkProp* prop, bool onTop = false) {
    props[static_cast<size_t>(layer)].emplace_back(prop);
    (onTop ? overlay.Get() : renderer.Get())->AddViewProp(prop);
  }

  bool showBone(int bone) const { return in.selectedBone < 0 || bone == in.selectedBone; }

  // Screen-right direction of the camera hints (where side-by-side meshes go).
  glm::vec3 rightAxis() const {
    glm::vec3 d = in.viewDirection, u = in.viewUp;
    if (glm::length(d) == 0.0f) d = {0, 0, -1};
    if (glm::length(u) == 0.0f) u = {0, 1, 0};
    const glm::vec3 r = glm::cross(d, u);
    return glm::length(r) > 0.0f ? glm::normalize(r) : glm::vec3(1, 0, 0);
  }

  // Each build* adds the actors of its layers (scene_rig_layers.cpp, scene_field_layers.cpp,
  // scene_correction_layers.cpp); rebuild calls them all (scene.cpp).
  void rebuild();
  void buildMeshes();
  void buildSkeleton();
  void buildFields();
  void buildCulling();
  void buildCorrections();
  void applyVisibility();
  /// Parallel projection while meshes are shown side by side, perspective for one mesh
  /// (scene_camera.cpp); called by frameCamera and rebuild.
  void matchProjection();
  void updateClipping() {
    double b[6];
    box.toVtk(b, 0.1f * diag);
    renderer->ResetCameraClippingRange(b);
  }
};

}  // namespace isoskin::ui
