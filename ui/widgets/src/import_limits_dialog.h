#pragma once
// File > Import limits: the memory and CPU time the import worker may take (import_sandbox.h),
// so that a lower limit for untrusted files, or a higher one for a huge model, needs no
// command line. OK applies them to the document and keeps them (import_limits_settings.h).

#include <QDialog>

#include "isoskin/rig/import_sandbox.h"

class QDoubleSpinBox;
class QSpinBox;

namespace isoskin::ui {

class RigDocument;

class ImportLimitsDialog : public QDialog {
  Q_OBJECT

 public:
  /// Shows the document's limits as they are now.
  explicit ImportLimitsDialog(RigDocument& doc, QWidget* parent = nullptr);

  /// What the spin boxes say.
  ImportLimits limits() const;

 protected:
  void accept() override;

 private:
  void showLimits(const ImportLimits& limits);

  RigDocument& doc_;
  QSpinBox* memory_ = nullptr;
  QDoubleSpinBox* seconds_ = nullptr;
};

}  // namespace isoskin::ui
