#include "job_status.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

namespace isoskin::ui {

JobStatus::JobStatus(const QString& name, const QString& cancelText, QWidget* parent)
    : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  label_ = new QLabel(this);
  label_->setObjectName(name + "Label");
  bar_ = new QProgressBar(this);
  bar_->setObjectName(name + "Progress");
  bar_->setMaximumWidth(160);
  cancel_ = new QPushButton(cancelText, this);
  cancel_->setObjectName(name + "Cancel");
  row->addWidget(label_);
  row->addWidget(bar_);
  row->addWidget(cancel_);
  hide();
  connect(cancel_, &QPushButton::clicked, this, [this]() {
    showCancelling();
    if (onCancel) onCancel();
  });
}

void JobStatus::begin(const QString& text, bool busy) {
  label_->setText(text);
  cancel_->setEnabled(true);
  bar_->setRange(0, busy ? 0 : 100);  // 0 to 0: Qt's busy indicator
  bar_->setValue(0);
  show();
}

void JobStatus::setPercent(int percent) {
  bar_->setValue(percent);
}

void JobStatus::showCancelling() {
  label_->setText("cancelling...");
  cancel_->setEnabled(false);
}

void JobStatus::end() {
  hide();
}

}  // namespace isoskin::ui
