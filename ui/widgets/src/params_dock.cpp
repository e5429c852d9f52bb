#include "params_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "isoskin/ui/rig_document.h"
#include "params_panel.h"

namespace isoskin::ui {

ParamsDock::ParamsDock(RigDocument& document, QWidget* parent)
    : QDockWidget("Parameters", parent), doc_(document) {
  setObjectName("paramsDock");
  auto* paramsBox = new QWidget;
  auto* pl = new QVBoxLayout(paramsBox);
  panel_ = new ParamsPanel;
  pl->addWidget(panel_);
  bakeBar_ = new QProgressBar;
  bakeBar_->setRange(0, 100);
  bakeLabel_ = new QLabel("not baked");
  bakeLabel_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  auto* rebakeButton = new QPushButton("Re-bake");
  cancelButton_ = new QPushButton("Cancel");
  cancelButton_->setEnabled(false);
  buttons->addWidget(rebakeButton);
  buttons->addWidget(cancelButton_);
  pl->addWidget(bakeBar_);
  pl->addWidget(bakeLabel_);
  pl->addLayout(buttons);
  pl->addStretch(1);
  connect(rebakeButton, &QPushButton::clicked, &doc_, [this]() { doc_.rebake(); });
  connect(cancelButton_, &QPushButton::clicked, &doc_, [this]() { doc_.cancelBake(); });
  panel_->onChanged = [this]() { rebakeDelay_.start(); };
  rebakeDelay_.setSingleShot(true);
  rebakeDelay_.setInterval(300);
  connect(&rebakeDelay_, &QTimer::timeout, &doc_, [this]() { doc_.setParams(panel_->params()); });
  setWidget(paramsBox);

  panel_->setParams(doc_.params());
  connect(&doc_, &RigDocument::paramsChanged, this,
          [this](const ImplicitSkinningParams& p) { panel_->setParams(p); });
  connect(&doc_, &RigDocument::bakeStateChanged, this, &ParamsDock::showBakeState);
}

void ParamsDock::showBakeState() {
  bakeBar_->setValue(doc_.bakeProgress());
  bakeLabel_->setText(doc_.bakeMessage());
  cancelButton_->setEnabled(doc_.isBaking());
}

}  // namespace isoskin::ui
