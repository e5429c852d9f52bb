#pragma once
// The VTK scene of the rig inspector, built from a SceneInput. No Qt: the GUI puts its
// renderers in a QVTKOpenGLNativeWidget's window, the CLI in an offscreen window
// (offscreen.h). VTK types are only forward-declared here.

#include <memory>

#include "isoskin/ui/scene_input.h"

class vtkRenderer;
class vtkRenderWindow;

namespace isoskin::ui {

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Replaces what is shown. Actors are reused; the camera is not moved (see frameCamera).
  void setInput(SceneInput input);
  const SceneInput& input() const;

  void setLayers(const LayerSet& layers);
  void setLayerVisible(Layer layer, bool visible);
  const LayerSet& layers() const;

  void setSelectedBone(int bone);
  void setHighlightedVertex(int vertex);

  /// Points the camera along the input's view hints and fits the model's box (meshes side by
  /// side, skeleton, iso-surfaces) to the attached window's aspect. Meshes side by side are seen
  /// in parallel projection (a perspective camera would see each from another side), one mesh
  /// in perspective; setInput switches when the count changes.
  void frameCamera();

  /// The vertex of the corrected mesh (SceneInput::correctedMesh) nearest to the surface point
  /// under display position (x, y) (VTK display pixels: origin bottom left), or -1 when the
  /// mesh is not hit. Needs a rendered window.
  int pickVertex(double x, double y);
  /// Where vertex `vertex` of the corrected mesh is drawn (display pixels); false when it does
  /// not exist.
  bool vertexDisplayPosition(int vertex, double& x, double& y);

  /// Adds the scene's renderers (the main one and the skeleton overlay on layer 1) to a
  /// window; removes them from the window they were in.
  void attach(vtkRenderWindow* window);
  vtkRenderer* renderer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoskin::ui
