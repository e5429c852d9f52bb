#pragma once
// The state of a RigDocument, shared by its sources: rig_document.cpp (the timeline, posing and
// the scene), rig_document_import.cpp (opening a model, the import job) and
// rig_document_bake.cpp (the fields and the bake job).

#include <map>
#include <memory>
#include <optional>
#include <string>

#include <QFutureWatcher>
#include <QTimer>

#include "bake_job.h"
#include "import_job.h"
#include "isoskin/rig/pose.h"
#include "isoskin/skinning/deformer.h"
#include "isoskin/ui/rig_document.h"
#include "tracking_job.h"

namespace isoskin::ui {

struct RigDocument::Impl {
  RigDocument* self = nullptr;
  // The model.
  std::shared_ptr<const Rig> rig;
  QString path;
  int clip = -1;
  int frame = 0;
  double fps = 30.0;
  std::map<int, glm::vec3> rotations;  // joint -> degrees
  QString method = "implicit";
  int selectedBone = -1;
  int highlighted = -1;
  LayerSet layers = LayerSet::defaults();
  bool newModel = false;  // the next scene is the model's first

  // The import of the next model.
  ImportJob importJob;
  ImportLimits importLimits;

  // Fields and the implicit deformer for `rig`.
  ImplicitSkinningParams params;
  std::shared_ptr<const BakedFields> fields;
  RigFields geometry;
  bool haveGeometry = false;
  std::shared_ptr<ImplicitDeformer> deformer;
  std::shared_ptr<const Rig> deformerRig;
  QString bakeStatus = "not baked";
  QString bakeMessage = "not baked";
  int bakeProgress = -1;
  // correction.mode = tracking: the implicit mesh is tracked in the background (tracking_job.h);
  // the newest frame done is shown until the asked one is, and a request that failed or that
  // the user cancelled is not asked again until something changes.
  TrackingJob tracking;
  std::shared_ptr<const TrackedFrame> tracked;
  std::optional<TrackingRequest> trackingFailed;
  std::optional<TrackingRequest> trackingCancelled;
  QString trackingError;
  // LBS, DQS and Delta Mush for `rig`, made once per model (Delta Mush smooths the rest mesh
  // when it is made), not once per frame.
  std::map<std::string, std::unique_ptr<Deformer>> baseDeformers;

  // The running job.
  QFutureWatcher<BakeResult> watcher;
  std::shared_ptr<BakeProgress> progress;
  bool restartWhenDone = false;
  bool baking = false;  // from startBake until bakeDone has taken the result
  QTimer progressTimer;
  // Returns the freed memory to the system (freed_memory.h) once a model or its fields have
  // been replaced and the worker threads have let go of their copies: a burst of changes
  // trims once.
  QTimer trimSoon;

  // What is shown.
  SceneInput shown;
  std::vector<Correction> corrections;
  QString note;

  std::vector<glm::vec3> baseSkinned(const Pose& pose, const std::string& name);
  Pose currentPose() const;
  /// Replaces the implicit deformer (nullptr: none), dropping what was tracked with the old one.
  void setDeformer(std::shared_ptr<ImplicitDeformer> d);
  /// The implicit method is shown and its deformer tracks.
  bool tracks() const;
  /// The frame the scene asks the tracking for: this deformer, rig, sequence and frame.
  TrackingRequest wanted() const;
  /// Shows the current frame. Under tracking: once it is tracked; until then the newest frame
  /// tracked (a frame behind while playing), or the base skinning, with the tracking asked for.
  void updateScene();
  /// Shows `pose` with `implicit` as the implicit mesh (nullptr: deformed now, or the base).
  void showScene(const Pose& pose, const TrackedFrame* implicit);
  void trackingDone(const TrackedFrame& result);
  int frames() const;
  void startBake();
  void pollProgress();
  void bakeDone();
  /// Shows the result of an import: the model in place, or the error.
  void importDone(const ImportResult& result);
  void install(const ImportResult& result);
  void loadSettings();
};

}  // namespace isoskin::ui
