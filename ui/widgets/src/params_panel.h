#pragma once
// The parameters panel: the tunables of ImplicitSkinningParams that a rigger tries first.

#include <functional>

#include <QWidget>

#include "isoskin/base/params.h"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace isoskin::ui {

class ParamsPanel : public QWidget {
 public:
  explicit ParamsPanel(QWidget* parent = nullptr);
  /// Shows `params` without calling onChanged.
  void setParams(const ImplicitSkinningParams& params);
  /// The shown values on top of the last setParams (the keys the panel lacks keep theirs).
  ImplicitSkinningParams params() const;
  /// Called when the user changes a value.
  std::function<void()> onChanged;

  QComboBox* mode = nullptr;
  QDoubleSpinBox* h = nullptr;
  QSpinBox* perBone = nullptr;
  QSpinBox* resolution = nullptr;
  QComboBox* op = nullptr;
  QComboBox* base = nullptr;
  QComboBox* correction = nullptr;     // correction.mode
  QDoubleSpinBox* poseStep = nullptr;  // tracking.bind_step_degrees
  QDoubleSpinBox* sigma = nullptr;
  QDoubleSpinBox* epsilon = nullptr;
  QDoubleSpinBox* contact = nullptr;
  QDoubleSpinBox* flat = nullptr;
  QSpinBox* iterations = nullptr;

 private:
  ImplicitSkinningParams shown_;
  bool updating_ = false;
};

}  // namespace isoskin::ui
