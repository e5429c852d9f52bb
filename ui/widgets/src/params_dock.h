#pragma once
// The Parameters dock: the parameters panel and the bake's progress bar, status, Re-bake and
// Cancel. An edit re-bakes in the background 300 ms after the last change; the previous fields
// stay until the new ones are ready.

#include <QDockWidget>
#include <QTimer>

class QLabel;
class QProgressBar;
class QPushButton;

namespace isoskin::ui {

class ParamsPanel;
class RigDocument;

class ParamsDock : public QDockWidget {
 public:
  ParamsDock(RigDocument& document, QWidget* parent);

 private:
  void showBakeState();

  RigDocument& doc_;
  ParamsPanel* panel_ = nullptr;
  QProgressBar* bakeBar_ = nullptr;
  QLabel* bakeLabel_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QTimer rebakeDelay_;
};

}  // namespace isoskin::ui
