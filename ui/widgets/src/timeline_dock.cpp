#include "timeline_dock.h"

#include <algorithm>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>

#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

TimelineDock::TimelineDock(RigDocument& document, QWidget* parent)
    : QDockWidget("Timeline", parent), doc_(document) {
  setObjectName("timelineDock");
  auto* time = new QWidget;
  auto* tl = new QHBoxLayout(time);
  clipBox_ = new QComboBox;
  clipBox_->setObjectName("clipBox");
  // Wide enough for the whole name: "HumanArmature|Man_Clapping" cut to "HumanArm" named no clip.
  clipBox_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  playButton_ = new QPushButton("Play");
  playButton_->setObjectName("playButton");
  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setObjectName("timeline");
  frameLabel_ = new QLabel("0 / 0");
  fpsBox_ = new QDoubleSpinBox;
  fpsBox_->setRange(1.0, 240.0);
  fpsBox_->setValue(doc_.fps());
  fpsBox_->setSuffix(" fps");
  tl->addWidget(new QLabel("clip"));
  tl->addWidget(clipBox_);
  tl->addWidget(playButton_);
  tl->addWidget(timeline_, 1);
  tl->addWidget(frameLabel_);
  tl->addWidget(fpsBox_);
  connect(clipBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), &doc_, [this](int c) {
    if (!updating_) doc_.setClip(c - 1);
  });
  connect(timeline_, &QSlider::valueChanged, &doc_, [this](int f) {
    if (!updating_) doc_.setFrame(f);
  });
  connect(playButton_, &QPushButton::clicked, this, &TimelineDock::togglePlaying);
  connect(fpsBox_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), &doc_, [this](double v) {
    if (!updating_) doc_.setFps(v);
  });
  playTimer_.setInterval(static_cast<int>(1000.0 / doc_.fps()));
  connect(&playTimer_, &QTimer::timeout, &doc_, [this]() {
    const int n = doc_.frameCount();
    if (n <= 1) return;
    doc_.setFrame((doc_.frame() + 1) % n);
  });
  setWidget(time);
  time->setMaximumHeight(time->sizeHint().height());

  connect(&doc_, &RigDocument::timelineChanged, this, &TimelineDock::showTimeline);
  connect(&doc_, &RigDocument::frameChanged, this, &TimelineDock::showFrame);
}

void TimelineDock::play() {
  playTimer_.start(static_cast<int>(1000.0 / doc_.fps()));
  playButton_->setText("Pause");
}

void TimelineDock::pause() {
  playTimer_.stop();
  playButton_->setText("Play");
}

bool TimelineDock::isPlaying() const {
  return playTimer_.isActive();
}

void TimelineDock::togglePlaying() {
  isPlaying() ? pause() : play();
}

void TimelineDock::showTimeline() {
  updating_ = true;
  clipBox_->clear();
  clipBox_->addItem("(rest pose)");
  for (const QString& c : doc_.clips())
    clipBox_->addItem(c);
  clipBox_->setCurrentIndex(doc_.clip() + 1);
  timeline_->setRange(0, std::max(0, doc_.frameCount() - 1));
  fpsBox_->setValue(doc_.fps());
  updating_ = false;
  playTimer_.setInterval(static_cast<int>(1000.0 / doc_.fps()));
  showFrame();
}

void TimelineDock::showFrame() {
  updating_ = true;
  timeline_->setValue(doc_.frame());
  frameLabel_->setText(QString("%1 / %2").arg(doc_.frame()).arg(doc_.frameCount() - 1));
  updating_ = false;
}

}  // namespace isoskin::ui
