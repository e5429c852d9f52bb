#include "export_status.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include "export_job.h"

namespace isoskin::ui {

ExportStatus::ExportStatus(ExportJob& job, QWidget* parent) : QWidget(parent), job_(job) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  label_ = new QLabel("exporting", this);
  bar_ = new QProgressBar(this);
  bar_->setObjectName("exportProgress");
  bar_->setRange(0, 100);
  bar_->setMaximumWidth(160);
  cancel_ = new QPushButton("Cancel export", this);
  cancel_->setObjectName("exportCancel");
  row->addWidget(label_);
  row->addWidget(bar_);
  row->addWidget(cancel_);
  hide();
  connect(cancel_, &QPushButton::clicked, this, [this]() {
    job_.cancel();
    label_->setText("cancelling...");
    cancel_->setEnabled(false);
  });
  connect(&job, &ExportJob::progressChanged, this, [this](int percent) {
    bar_->setValue(percent);
    if (job_.isCancelling()) label_->setText("cancelling...");
  });
  connect(&job, &ExportJob::started, this, [this]() {
    label_->setText("exporting");
    cancel_->setEnabled(true);
    bar_->setValue(0);
    show();
  });
  connect(&job, &ExportJob::finished, this, &QWidget::hide);
}

}  // namespace isoskin::ui
