#pragma once
// The Bones dock: the model's bones (select one to isolate its field, samples and slab) and
// three sliders that rotate the selected bone's joint on top of the clip (interactive posing).

#include <QDockWidget>

class QListWidget;
class QSlider;

namespace isoskin::ui {

class RigDocument;

class BonesDock : public QDockWidget {
 public:
  BonesDock(RigDocument& document, QWidget* parent);

 private:
  void fillBoneList();
  void showSelection(int bone);
  void showRotation();

  RigDocument& doc_;
  QListWidget* boneList_ = nullptr;
  QSlider* rot_[3] = {nullptr, nullptr, nullptr};
  bool updating_ = false;  // widgets being set from the document: no feedback
};

}  // namespace isoskin::ui
