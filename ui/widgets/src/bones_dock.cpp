#include "bones_dock.h"

#include <cmath>

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

BonesDock::BonesDock(RigDocument& document, QWidget* parent)
    : QDockWidget("Bones", parent), doc_(document) {
  setObjectName("bonesDock");
  auto* bones = new QWidget;
  auto* bl = new QVBoxLayout(bones);
  boneList_ = new QListWidget;
  boneList_->setObjectName("boneList");
  bl->addWidget(boneList_);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(QString("rotate %1").arg(axes[a])));
    rot_[a] = new QSlider(Qt::Horizontal);
    rot_[a]->setRange(-180, 180);
    rot_[a]->setObjectName(QString("rotate_%1").arg(axes[a]));
    row->addWidget(rot_[a]);
    bl->addLayout(row);
    connect(rot_[a], &QSlider::valueChanged, &doc_, [this]() {
      const int bone = doc_.selectedBone();
      if (updating_ || bone < 0) return;
      const int joint = doc_.sceneInput().bones.at(static_cast<size_t>(bone)).joint;
      doc_.setJointRotation(joint, static_cast<float>(rot_[0]->value()),
                            static_cast<float>(rot_[1]->value()),
                            static_cast<float>(rot_[2]->value()));
    });
  }
  auto* resetPose = new QPushButton("Reset pose");
  bl->addWidget(resetPose);
  connect(resetPose, &QPushButton::clicked, &doc_, [this]() { doc_.resetPose(); });
  connect(boneList_, &QListWidget::currentRowChanged, &doc_, [this](int row) {
    if (!updating_) doc_.selectBone(row - 1);
  });
  setWidget(bones);

  connect(&doc_, &RigDocument::modelLoaded, this, &BonesDock::fillBoneList);
  connect(&doc_, &RigDocument::boneSelected, this, &BonesDock::showSelection);
  connect(&doc_, &RigDocument::poseChanged, this, &BonesDock::showRotation);
}

void BonesDock::fillBoneList() {
  const SceneInput& shown = doc_.sceneInput();
  updating_ = true;
  boneList_->clear();
  boneList_->addItem("(all bones)");
  for (size_t b = 0; b < shown.bones.size(); ++b) {
    auto* item = new QListWidgetItem(QString::fromStdString(shown.bones[b].name));
    const glm::vec3 c = boneColour(static_cast<int>(b));
    item->setForeground(QColor::fromRgbF(c.x, c.y, c.z));
    boneList_->addItem(item);
  }
  boneList_->setCurrentRow(doc_.selectedBone() + 1);
  updating_ = false;
}

void BonesDock::showSelection(int bone) {
  updating_ = true;
  boneList_->setCurrentRow(bone + 1);
  updating_ = false;
  showRotation();
  for (QSlider* s : rot_)
    s->setEnabled(bone >= 0);
}

// The sliders show the selected joint's extra rotation (zero without a selection).
void BonesDock::showRotation() {
  const int bone = doc_.selectedBone();
  const std::vector<BoneInfo>& bones = doc_.sceneInput().bones;
  glm::vec3 deg(0.0f);
  if (bone >= 0 && static_cast<size_t>(bone) < bones.size())
    deg = doc_.jointRotation(bones[static_cast<size_t>(bone)].joint);
  updating_ = true;
  for (int a = 0; a < 3; ++a)
    rot_[a]->setValue(static_cast<int>(std::lround(deg[a])));
  updating_ = false;
}

}  // namespace isoskin::ui
