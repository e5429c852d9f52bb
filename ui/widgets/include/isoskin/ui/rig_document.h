#pragma once
// The rig inspector's document: what is open and what is shown of it. It holds the loaded rig
// (imported in the background), its baked fields and the implicit deformer (re-fit and re-baked
// in the background), the method, the layers, the clip and frame, the posing, the selected bone
// and highlighted vertex, and the scene and corrections of the current frame. The docks and the
// viewport observe it through its signals and change it through its setters; none of them talks
// to another. Qt and plain data only: the import and bake jobs, the deformers and VTK stay in
// the .cpp files.

#include <map>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>
#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/implicit/correction.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/ui/scene_input.h"

namespace isoskin {
struct BakedFields;  // isoskin/fields/bone_field.h
}  // namespace isoskin

namespace isoskin::ui {

class RigDocument : public QObject {
  Q_OBJECT

 public:
  /// Reads the persisted method, layers, frame rate, parameters and import limits (QSettings).
  explicit RigDocument(QObject* parent = nullptr);
  /// Cancels a running bake and waits for it.
  ~RigDocument() override;

  /// The model name of the built-in arm, for open().
  static const char* const kDefaultModel;

  // The model.
  /// Opens a model (.gltf, .glb, .fbx, .dae, or kDefaultModel) with extra animation files.
  /// Files are read in the import worker process under importLimits() (isoskin/rig/
  /// import_sandbox.h), waited for in a worker thread: importStarted now; once read,
  /// modelLoaded (the model in place and its bake started) or errorOccurred naming the file (the
  /// current model stays), then importFinished. Opening while an import runs replaces it (one
  /// importFinished, for the last). The built-in arm without animation files reads no file: it
  /// is in place when open returns (an import running is cancelled).
  void open(const QString& path, const QStringList& anims = {});
  /// From open() of a file until its importFinished.
  bool isImporting() const;
  /// Stops the running import: its worker process is killed and the current model stays.
  void cancelImport();
  /// The limits of the import worker: isoskin-cli's defaults, replaced by those File > Import
  /// limits kept, and for one session by --import-memory and --import-seconds on the GUI's
  /// command line.
  void setImportLimits(const ImportLimits& limits);
  ImportLimits importLimits() const;
  /// The path given to open() (kDefaultModel for the arm); empty before the first model.
  QString path() const;
  /// The model shown: "arm" for the default rig, else the file's path.
  QString modelPath() const;
  /// The rig open (nullptr before the first model). Shared, so that an export running in the
  /// background keeps it while another model is opened.
  std::shared_ptr<const Rig> rig() const;
  /// The clips of the model, in the rig's order.
  QStringList clips() const;

  // The method.
  /// "implicit", "lbs", "dqs", "deltamush", and "lbs|dqs", "lbs|implicit", "dqs|implicit"
  /// (two shown side by side).
  static QStringList methods();
  /// Ignored unless one of methods().
  void setMethod(const QString& method);
  QString method() const;

  // The layers.
  void setLayerVisible(Layer layer, bool visible);
  LayerSet layers() const;

  // The timeline: the clip (-1: the rest pose) and its frame at fps.
  void setClip(int clip);
  int clip() const;
  /// Frames of the clip at fps (1 for the rest pose).
  int frameCount() const;
  void setFrame(int frame);
  int frame() const;
  /// Clamped to [1, 240].
  void setFps(double fps);
  double fps() const;

  // Posing and selection.
  /// An extra rotation (degrees about the joint's local x, y, z) on top of the clip.
  void setJointRotation(int joint, float rx, float ry, float rz);
  /// The extra rotation of `joint` (zero when it has none).
  glm::vec3 jointRotation(int joint) const;
  /// Every extra rotation: joint -> degrees.
  std::map<int, glm::vec3> jointRotations() const;
  /// Drops every extra rotation.
  void resetPose();
  /// -1 shows every bone, else only that bone's field, samples and slab (a bone of
  /// sceneInput().bones; out of range selects -1).
  void selectBone(int bone);
  int selectedBone() const;
  /// A vertex of the first mesh shown, or -1 (out of range: -1).
  void highlightVertex(int vertex);
  int highlightedVertex() const;

  // Parameters and the bake.
  /// Validates and re-bakes; invalid parameters emit errorOccurred and paramsChanged with the
  /// parameters kept, and return false.
  bool setParams(const ImplicitSkinningParams& params);
  ImplicitSkinningParams params() const;
  /// Re-fits and re-bakes from scratch.
  void rebake();
  void cancelBake();
  /// From the start of a bake until its result is taken.
  bool isBaking() const;
  /// True when fields, iso-surfaces and the implicit deformer exist for the current model.
  bool hasFields() const;
  /// The fields of the current model when hasFields(), else nullptr. Shared, as rig() is.
  std::shared_ptr<const BakedFields> fields() const;
  /// "not baked", "baking", "baking 40%", "baked in 1.2 s", "cancelled", "failed: ...".
  QString bakeStatus() const;
  /// The longer text for the bake's label (with the warnings, "cancelling...").
  QString bakeMessage() const;
  /// The bake's progress bar value, 0 to 100 (-1 before the first bake).
  int bakeProgress() const;

  // What is shown.
  /// The scene of the current frame, and its corrections (empty unless the first method is
  /// implicit and the fields exist).
  const SceneInput& sceneInput() const;
  const std::vector<Correction>& corrections() const;
  /// Under correction.mode = tracking the implicit mesh is tracked in a worker thread: the
  /// scene shows the newest frame tracked (or, before the first, the base skinning) until the
  /// current one is, and sceneNote() says so. True while a frame is being tracked.
  bool isTracking() const;
  /// The frame being tracked to (-1 when none) and the percentage of its way.
  int trackingFrame() const;
  int trackingPercent() const;
  /// Stops tracking (the scene keeps the newest frame tracked and sceneNote() says which frame
  /// was cancelled; it is asked for again once the frame, the pose, the fields or the method
  /// shown change).
  void cancelTracking();
  /// Why the scene shows something else than asked ("implicit: the fields are not baked yet,
  /// ..."), or empty.
  QString sceneNote() const;

  /// Writes the method, layers, frame rate and parameters (QSettings).
  void saveSettings() const;

 signals:
  /// An import of `path` began (or replaced the one running).
  void importStarted(const QString& path);
  /// The import of `path` was cancelled (before importFinished(false)).
  void importCancelled(const QString& path);
  /// The import ended: ok when its model is in place (after modelLoaded), false when it failed
  /// (after errorOccurred) or was cancelled (after importCancelled).
  void importFinished(bool ok);
  /// A new model is in place, its scene shown and its bake started.
  void modelLoaded(const QString& path);
  /// The scene (and corrections) changed; `newModel` for the first scene of a model.
  void sceneChanged(bool newModel);
  void methodChanged(const QString& method);
  void layersChanged();
  /// The clip, the frame count or the frame rate changed (the clip list on modelLoaded).
  void timelineChanged();
  void frameChanged(int frame);
  /// The extra joint rotations changed.
  void poseChanged();
  void boneSelected(int bone);
  void vertexHighlighted(int vertex);
  /// The parameters shown should be these (after a change, or after a refused one).
  void paramsChanged(const ImplicitSkinningParams& params);
  /// isTracking, trackingFrame or trackingPercent changed (about ten times a second while a
  /// frame takes long, and at its end).
  void trackingStateChanged();
  /// bakeStatus, bakeMessage, bakeProgress or isBaking changed.
  void bakeStateChanged();
  /// A bake ended (not when it is restarted at once); ok when its fields are in use.
  void bakeFinished(bool ok);
  /// Something the import repaired or noticed.
  void warning(const QString& text);
  /// A model that cannot be opened, a failed bake, refused parameters.
  void errorOccurred(const QString& title, const QString& text);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoskin::ui
