#pragma once
// The Diagnostics dock: the Figure-3 chart of the frame's per-vertex corrections (bars and
// histogram) and the record of the highlighted vertex. A click on a bar highlights its vertex.

#include <QDockWidget>

class QLabel;

namespace isoskin::ui {

class ChartView;
class RigDocument;

class DiagnosticsDock : public QDockWidget {
 public:
  DiagnosticsDock(RigDocument& document, QWidget* parent);
  ChartView* chart() const { return chart_; }

 private:
  void updateChart();

  RigDocument& doc_;
  ChartView* chart_ = nullptr;
  QLabel* pickLabel_ = nullptr;
};

}  // namespace isoskin::ui
