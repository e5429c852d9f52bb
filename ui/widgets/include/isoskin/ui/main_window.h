#pragma once
// The rig inspector's main window: it makes the document (rig_document.h), the 3D viewport and
// the docks (bones and posing, parameters with background re-bake, diagnostics chart, timeline,
// layers) and wires each to the document; it holds the menus, drag and drop, recent files,
// error dialogs and the window's settings. The methods below are the document's and the docks'
// (for scripts and tests). Qt and plain data only: VTK lives in the .cpp files.

#include <memory>
#include <vector>

#include <QMainWindow>
#include <QStringList>

#include "isoskin/base/params.h"
#include "isoskin/implicit/correction.h"
#include "isoskin/ui/animation_export.h"
#include "isoskin/ui/scene_input.h"

class QAction;
class QDialog;
class QMessageBox;

namespace isoskin::ui {

class RigDocument;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a model (.gltf, .glb, .fbx, .dae, or "default" for the built-in arm) with extra
  /// animation files in the background (RigDocument::open): the status bar shows a busy bar and
  /// Cancel meanwhile; once read, the model is framed and its bake starts. On failure the current
  /// model stays and an error dialog (non-blocking, errorDialog()) names the file. importFinished
  /// tells the end. File > Open, Open recent and a drop come here.
  void openFile(const QString& path, const QStringList& anims = {});
  /// The built-in arm, in place when this returns.
  void openDefaultRig();
  /// From openFile() until importFinished.
  bool isImporting() const;
  /// Stops the running import (its worker process is killed); the current model stays.
  void cancelImport();
  /// The model shown: "arm" for the default rig, else the file's path.
  QString modelPath() const;
  QStringList recentFiles() const;

  /// The skinning methods offered ("implicit", "lbs", "dqs", "deltamush", and "lbs|dqs",
  /// "lbs|implicit", "dqs|implicit": two shown side by side) and the one shown.
  static QStringList methods();
  void setMethod(const QString& method);
  QString method() const;

  /// The action toggling a layer (checkable, with its shortcut).
  QAction* layerAction(Layer layer) const;
  LayerSet layers() const;

  /// Timeline: clips of the model, frame of the current clip at fps.
  QStringList clips() const;
  void setClip(int clip);
  int clip() const;
  int frameCount() const;
  void setFrame(int frame);
  int frame() const;
  void setFps(double fps);
  void play();
  void pause();
  bool isPlaying() const;

  /// Posing: an extra rotation (degrees about local x, y, z) of a joint on top of the clip.
  void setJointRotation(int joint, float rx, float ry, float rz);
  /// Bone list: -1 shows every bone, else only that bone's field, samples and slab.
  void selectBone(int bone);
  int selectedBone() const;
  /// Highlights a vertex in the viewport and its bar in the chart (-1: none).
  void highlightVertex(int vertex);
  int highlightedVertex() const;

  /// Parameters: setting them (or editing the panel) re-bakes in the background.
  void setParams(const ImplicitSkinningParams& params);
  ImplicitSkinningParams params() const;
  void rebake();
  void cancelBake();
  bool isBaking() const;
  /// True when fields, iso-surfaces and the implicit deformer exist for the current model.
  bool hasFields() const;
  /// "baked in 1.2 s", "cancelled", "failed: ...", "baking 40%".
  QString bakeStatus() const;

  /// What the viewport shows now, and its corrections (empty unless the first method is
  /// implicit and the fields exist).
  const SceneInput& sceneInput() const;
  const std::vector<Correction>& corrections() const;

  /// Rendered images of the viewport and of the chart.
  QImage viewportImage();
  QImage chartImage();
  /// Widget-local positions for driving clicks in tests and scripts.
  QWidget* viewportWidget() const;
  QWidget* chartWidget() const;
  QPoint vertexPosition(int vertex);
  QPoint barPosition(int vertex);

  /// Points the camera at the model as posed now, fitting the viewport.
  void frameModel();

  /// File > Export animation (Ctrl+E): opens the export dialog (window-modal, exportDialog()
  /// while open), whose Export calls exportAnimation.
  void showExportDialog();
  QDialog* exportDialog() const;
  /// Writes the document's model, clip, frame rate and posing as `what` says, in a worker
  /// thread with a progress bar and Cancel in the status bar; exportFinished tells the end (the
  /// status bar says what was written, an error dialog why not). Refused with an error dialog
  /// and false: another export running, an unknown format, implicit without fields, frames
  /// outside the clip.
  bool exportAnimation(const AnimationExport& what);
  /// The running export stops at its next frame and leaves no file.
  void cancelExport();
  bool isExporting() const;

  /// File > Import limits: opens the dialog of the import worker's memory and CPU time
  /// (window-modal, importLimitsDialog() while open), whose OK sets document().importLimits(),
  /// keeps them for the next start (QSettings) and says so in the status bar.
  void showImportLimitsDialog();
  QDialog* importLimitsDialog() const;

  /// What is open and shown: the object every dock observes.
  RigDocument& document() const;

  /// The last error dialog while it is open, else nullptr.
  QMessageBox* errorDialog() const;

 signals:
  void modelLoaded(const QString& path);
  /// An import ended: ok when its model is in place.
  void importFinished(bool ok);
  void bakeFinished(bool ok);
  void frameChanged(int frame);
  void vertexHighlighted(int vertex);
  /// An export ended: ok when its files are written; `message` as shown in the status bar or
  /// the error dialog.
  void exportFinished(bool ok, const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoskin::ui
