#pragma once
// File > Export animation's dialog: the output file (glTF binary or text, PC2, MDD, OBJ
// frames), the glTF mode, the point caches' axes, the method and the frames of the document's
// clip. It only chooses: MainWindow::exportAnimation runs the choice in the background
// (export_job.h).

#include <functional>

#include <QDialog>

#include "isoskin/ui/animation_export.h"

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace isoskin::ui {

class RigDocument;

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  /// Filled from the document as it is now: its method (the right-hand one of a pair), its
  /// whole clip (the one frame of the rest pose without a clip), and the folder, format, glTF
  /// mode and axes of the last export (QSettings).
  explicit ExportDialog(const RigDocument& doc, QWidget* parent = nullptr);

  AnimationExport choice() const;

  /// Called by Export with choice(): true (the export started) closes the dialog, false (an
  /// error was shown) keeps it open.
  std::function<bool(const AnimationExport&)> onExport;

 protected:
  void accept() override;

 private:
  void browse();
  /// Enables the options of the file's format and the Export button; says what will be written.
  void refresh();

  int frameCount_ = 1;
  double fps_ = 30.0;
  QString clipName_;
  QLineEdit* path_ = nullptr;
  QLabel* format_ = nullptr;
  QComboBox* method_ = nullptr;
  QComboBox* gltf_ = nullptr;
  QComboBox* axes_ = nullptr;
  QSpinBox* first_ = nullptr;
  QSpinBox* last_ = nullptr;
  QSpinBox* step_ = nullptr;
  QLabel* frames_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace isoskin::ui
