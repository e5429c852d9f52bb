#pragma once
// The Method tool bar: which skinning the viewport shows (methods() of the document: one
// method, or two side by side).

#include <QToolBar>

class QComboBox;

namespace isoskin::ui {

class RigDocument;

class MethodBar : public QToolBar {
 public:
  MethodBar(RigDocument& document, QWidget* parent);

 private:
  RigDocument& doc_;
  QComboBox* methodBox_ = nullptr;
  bool updating_ = false;  // the box being set from the document: no feedback
};

}  // namespace isoskin::ui
