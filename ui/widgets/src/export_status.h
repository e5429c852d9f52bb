#pragma once
// The status bar's part of a background export: a progress bar and Cancel, shown while the
// export job runs.

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace isoskin::ui {

class ExportJob;

class ExportStatus : public QWidget {
  Q_OBJECT

 public:
  /// The job must outlive the widget's use of Cancel (MainWindow holds both).
  ExportStatus(ExportJob& job, QWidget* parent = nullptr);

 private:
  ExportJob& job_;
  QLabel* label_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QPushButton* cancel_ = nullptr;
};

}  // namespace isoskin::ui
