#include "isoskin/ui/scene_input.h"

namespace isoskin::ui {

namespace {
constexpr const char* kLayerNames[kLayerCount] = {"mesh",    "skeleton",   "isosurfaces", "culling",
                                                  "samples", "correction", "stops"};
}  // namespace

const char* layerName(Layer layer) {
  return kLayerNames[static_cast<size_t>(layer)];
}

bool parseLayer(const std::string& name, Layer& layer) {
  for (size_t i = 0; i < kLayerCount; ++i) {
    if (name == kLayerNames[i]) {
      layer = static_cast<Layer>(i);
      return true;
    }
  }
  if (name == "iso") {
    layer = Layer::IsoSurfaces;
    return true;
  }
  if (name == "stopreasons") {
    layer = Layer::StopReasons;
    return true;
  }
  return false;
}

LayerSet LayerSet::defaults() {
  LayerSet s;
  s.set(Layer::Mesh, true);
  return s;
}

std::string stopReasonLabel(StopReason reason) {
  std::string label = isoskin::stopReasonName(reason);
  for (char& c : label)
    if (c == '_') c = ' ';
  return label;
}

glm::vec3 stopReasonColour(StopReason reason) {
  switch (reason) {
    case StopReason::Converged:
      return {0.20f, 0.70f, 0.30f};
    case StopReason::Contact:
      return {1.00f, 0.55f, 0.00f};
    case StopReason::MaxIterations:
      return {0.85f, 0.10f, 0.10f};
    case StopReason::WorseStep:
      return {0.60f, 0.30f, 0.80f};
    case StopReason::FlatGradient:
      return {0.20f, 0.40f, 0.95f};
    case StopReason::LowConfidence:
      return {0.55f, 0.55f, 0.55f};
  }
  return {1.0f, 1.0f, 1.0f};
}

glm::vec3 boneColour(int bone) {
  // Tableau 10: distinct and readable on the grey background.
  static const glm::vec3 palette[] = {{0.122f, 0.467f, 0.706f}, {1.000f, 0.498f, 0.055f},
                                      {0.173f, 0.627f, 0.173f}, {0.839f, 0.153f, 0.157f},
                                      {0.580f, 0.404f, 0.741f}, {0.549f, 0.337f, 0.294f},
                                      {0.890f, 0.467f, 0.761f}, {0.498f, 0.498f, 0.498f},
                                      {0.737f, 0.741f, 0.133f}, {0.090f, 0.745f, 0.812f}};
  constexpr int n = sizeof(palette) / sizeof(palette[0]);
  const int i = bone < 0 ? 0 : bone % n;
  return palette[i];
}

void setCorrections(SceneInput& scene, const std::vector<Correction>& corrections) {
  scene.correctionMagnitude.resize(corrections.size());
  scene.stopReasons.resize(corrections.size());
  for (size_t i = 0; i < corrections.size(); ++i) {
    scene.correctionMagnitude[i] = corrections[i].magnitude;
    scene.stopReasons[i] = corrections[i].stop;
  }
}

}  // namespace isoskin::ui
