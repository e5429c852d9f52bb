#include "diagnostics_dock.h"

#include <QLabel>
#include <QVBoxLayout>

#include "isoskin/ui/rig_document.h"
#include "vtk_views.h"

namespace isoskin::ui {

DiagnosticsDock::DiagnosticsDock(RigDocument& document, QWidget* parent)
    : QDockWidget("Diagnostics", parent), doc_(document) {
  setObjectName("diagnosticsDock");
  auto* diag = new QWidget;
  auto* dl = new QVBoxLayout(diag);
  chart_ = new ChartView;
  chart_->onBarClicked = [this](int v) { doc_.highlightVertex(v); };
  pickLabel_ = new QLabel("click a vertex or a bar");
  dl->addWidget(chart_, 1);
  dl->addWidget(pickLabel_);
  setWidget(diag);

  connect(&doc_, &RigDocument::sceneChanged, this, &DiagnosticsDock::updateChart);
  connect(&doc_, &RigDocument::vertexHighlighted, this, &DiagnosticsDock::updateChart);
}

void DiagnosticsDock::updateChart() {
  const std::vector<Correction>& corrections = doc_.corrections();
  const int highlighted = doc_.highlightedVertex();
  PerVertexValues values;
  values.valueLabel = "|correction| (model units)";
  if (corrections.empty()) {
    values.title = "no corrections: choose the implicit method (after the bake)";
  } else {
    values.title = QString("per-vertex correction, frame %1").arg(doc_.frame()).toStdString();
    values.values.reserve(corrections.size());
    for (const Correction& c : corrections)
      values.values.push_back(c.magnitude);
  }
  chart_->setValues(values, highlighted);
  if (highlighted >= 0 && static_cast<size_t>(highlighted) < corrections.size()) {
    const Correction& c = corrections[static_cast<size_t>(highlighted)];
    pickLabel_->setText(
        QString("vertex %1: |correction| %2, %3 steps, stop: %4, residual %5, confidence "
                "%6%7%8%9%10%11")
            .arg(highlighted)
            .arg(static_cast<double>(c.magnitude), 0, 'g', 4)
            .arg(c.iterations)
            .arg(QString::fromStdString(stopReasonLabel(c.stop)))
            .arg(static_cast<double>(c.residual), 0, 'g', 3)
            .arg(static_cast<double>(c.confidence), 0, 'g', 2)
            .arg(c.guarded ? ", taken back where skin crossed skin" : "")
            .arg(c.unfolded ? ", smoothed out of a fold" : "")
            .arg(c.repaired ? ", put back to its side of a crease" : "")
            .arg(c.pushed ? ", pushed back through skin it crossed" : "")
            .arg(c.despiked ? ", smoothed out of a spike" : ""));
  } else if (highlighted >= 0) {
    pickLabel_->setText(QString("vertex %1 (no correction for this method)").arg(highlighted));
  } else {
    pickLabel_->setText("click a vertex or a bar");
  }
}

}  // namespace isoskin::ui
