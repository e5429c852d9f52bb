#include "import_limits_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include "import_limits_settings.h"
#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

ImportLimitsDialog::ImportLimitsDialog(RigDocument& doc, QWidget* parent)
    : QDialog(parent), doc_(doc) {
  setObjectName("importLimitsDialog");
  setWindowTitle("Import limits");

  memory_ = new QSpinBox(this);
  memory_->setObjectName("importMemory");
  memory_->setRange(kMinImportMiB, kMaxImportMiB);
  memory_->setSuffix(" MiB");
  seconds_ = new QDoubleSpinBox(this);
  seconds_->setObjectName("importSeconds");
  seconds_->setRange(kMinImportSeconds, kMaxImportSeconds);
  seconds_->setDecimals(1);
  seconds_->setSuffix(" s");
  auto* note = new QLabel(
      "Model files are read in a separate process that stops at these limits: the wall clock "
      "allows 1.5 times the CPU time. They apply to the next file opened and are kept; "
      // Non-breaking hyphens (U+2011): the option names do not break across lines.
      "\u2011\u2011import\u2011memory and \u2011\u2011import\u2011seconds override them for one "
      "session.",
      this);
  note->setWordWrap(true);

  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &ImportLimitsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ImportLimitsDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          [this]() { showLimits(ImportLimits{}); });

  auto* form = new QFormLayout(this);
  form->addRow("Memory", memory_);
  form->addRow("CPU time", seconds_);
  form->addRow(note);
  form->addRow(buttons);
  setMinimumWidth(420);
  showLimits(doc.importLimits());
}

ImportLimits ImportLimitsDialog::limits() const {
  ImportLimits l;
  l.memoryBytes = static_cast<uint64_t>(memory_->value()) * 1048576u;
  l.setSeconds(seconds_->value());
  return l;
}

void ImportLimitsDialog::showLimits(const ImportLimits& limits) {
  memory_->setValue(importMiB(limits));
  seconds_->setValue(limits.cpuSeconds);
}

void ImportLimitsDialog::accept() {
  const ImportLimits l = limits();
  doc_.setImportLimits(l);
  storeImportLimits(l);
  QDialog::accept();
}

}  // namespace isoskin::ui
