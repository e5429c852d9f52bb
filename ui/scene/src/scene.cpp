#include "isoskin/ui/scene.h"

#include <algorithm>

#include <vtkRenderWindow.h>

#include "isoskin/base/error.h"
#include "scene_impl.h"
#include "vtk_shapes.h"

namespace isoskin::ui {

namespace {

const glm::vec3 kBackground{0.32f, 0.34f, 0.40f};

}  // namespace

Scene::Impl::Impl() {
  renderer->SetBackground(kBackground.x, kBackground.y, kBackground.z);
  renderer->SetUseDepthPeeling(1);
  renderer->SetMaximumNumberOfPeels(8);
  renderer->SetOcclusionRatio(0.0);
  overlay->SetLayer(1);
  overlay->SetActiveCamera(renderer->GetActiveCamera());
  overlay->InteractiveOff();
}

void Scene::Impl::rebuild() {
  renderer->RemoveAllViewProps();
  overlay->RemoveAllViewProps();
  for (auto& p : props)
    p.clear();
  primary = primaryCorrection = nullptr;
  primaryOffset = glm::vec3(0.0f);
  box = Box();
  for (const MeshInstance& m : in.meshes) {
    if (m.positions.size() != (in.meshes.front().positions.size()))
      throw InputError("scene", "mesh '" + m.label + "' has another vertex count");
  }
  if (!in.meshes.empty())
    for (const glm::vec3& p : in.meshes.front().positions)
      box.add(p);
  for (const glm::vec3& p : in.skeleton.positions)
    box.add(p);
  for (const BoneSurface& s : in.isoSurfaces)
    for (const glm::vec3& p : s.mesh.positions)
      box.add(transformPoint(s.transform, p));
  diag = box.diagonal();
  buildMeshes();
  buildSkeleton();
  buildFields();
  buildCulling();
  buildCorrections();
  applyVisibility();
  matchProjection();
  updateClipping();
}

void Scene::Impl::applyVisibility() {
  for (size_t l = 0; l < kLayerCount; ++l)
    for (auto& p : props[l])
      p->SetVisibility(layers.on[l]);
  const bool correction = layers[Layer::Correction] && primaryCorrection != nullptr;
  if (primary != nullptr) primary->SetVisibility(layers[Layer::Mesh] && !correction);
  if (primaryCorrection != nullptr) primaryCorrection->SetVisibility(correction);
}

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() {
  attach(nullptr);
}

void Scene::setInput(SceneInput input) {
  impl_->in = std::move(input);
  impl_->rebuild();
}

const SceneInput& Scene::input() const {
  return impl_->in;
}

void Scene::setLayers(const LayerSet& layers) {
  impl_->layers = layers;
  impl_->applyVisibility();
}

void Scene::setLayerVisible(Layer layer, bool visible) {
  impl_->layers.set(layer, visible);
  impl_->applyVisibility();
}

const LayerSet& Scene::layers() const {
  return impl_->layers;
}

void Scene::setSelectedBone(int bone) {
  if (bone == impl_->in.selectedBone) return;
  impl_->in.selectedBone = bone;
  impl_->rebuild();
}

void Scene::setHighlightedVertex(int vertex) {
  if (vertex == impl_->in.highlightedVertex) return;
  impl_->in.highlightedVertex = vertex;
  impl_->rebuild();
}

void Scene::attach(vtkRenderWindow* window) {
  if (impl_->window == window) return;
  if (impl_->window != nullptr) {
    impl_->window->RemoveRenderer(impl_->overlay);
    impl_->window->RemoveRenderer(impl_->renderer);
  }
  impl_->window = window;
  if (window != nullptr) {
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(impl_->renderer);
    window->AddRenderer(impl_->overlay);
  }
}

vtkRenderer* Scene::renderer() {
  return impl_->renderer;
}

}  // namespace isoskin::ui
