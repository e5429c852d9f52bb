#pragma once
// The status bar's part of a background job (an export, an import): what it does, a progress
// bar (a busy one when the job knows no percentage) and Cancel; hidden while no job runs.
// MainWindow shows it from the job's signals and passes Cancel on.

#include <functional>

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace isoskin::ui {

class JobStatus : public QWidget {
  Q_OBJECT

 public:
  /// The children are named NAME + "Label", NAME + "Progress" and NAME + "Cancel" (for tests);
  /// the button says `cancelText`.
  JobStatus(const QString& name, const QString& cancelText, QWidget* parent = nullptr);

  /// Shows `text` and Cancel; `busy`: the bar moves without a percentage.
  void begin(const QString& text, bool busy);
  /// 0 to 100.
  void setPercent(int percent);
  /// The label says "cancelling..." and Cancel is disabled.
  void showCancelling();
  void end();

  /// Called when Cancel is clicked, after showCancelling().
  std::function<void()> onCancel;

 private:
  QLabel* label_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QPushButton* cancel_ = nullptr;
};

}  // namespace isoskin::ui
