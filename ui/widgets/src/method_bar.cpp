#include "method_bar.h"

#include <algorithm>

#include <QComboBox>
#include <QLabel>

#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

namespace {

QString methodLabel(const QString& m) {
  if (m == "lbs") return "LBS";
  if (m == "dqs") return "DQS";
  if (m == "implicit") return "implicit";
  if (m == "lbs|dqs") return "LBS | DQS";
  if (m == "dqs|implicit") return "DQS | implicit";
  if (m == "lbs|implicit") return "LBS | implicit";
  if (m == "deltamush") return "Delta Mush";
  return m;
}

}  // namespace

MethodBar::MethodBar(RigDocument& document, QWidget* parent)
    : QToolBar("Method", parent), doc_(document) {
  setObjectName("methodToolBar");
  addWidget(new QLabel(" method "));
  methodBox_ = new QComboBox;
  methodBox_->setObjectName("methodBox");
  for (const QString& m : RigDocument::methods())
    methodBox_->addItem(methodLabel(m), m);
  methodBox_->setCurrentIndex(std::max(0, RigDocument::methods().indexOf(doc_.method())));
  addWidget(methodBox_);
  connect(methodBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), &doc_, [this](int i) {
    if (!updating_) doc_.setMethod(methodBox_->itemData(i).toString());
  });
  connect(&doc_, &RigDocument::methodChanged, this, [this](const QString& m) {
    updating_ = true;
    methodBox_->setCurrentIndex(RigDocument::methods().indexOf(m));
    updating_ = false;
  });
}

}  // namespace isoskin::ui
