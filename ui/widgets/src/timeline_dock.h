#pragma once
// The Timeline dock: the clip, play and pause, the frame slider (scrubbing), the frame number
// and the frame rate. Playing advances the document's frame at its frame rate, looping.

#include <QDockWidget>
#include <QTimer>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace isoskin::ui {

class RigDocument;

class TimelineDock : public QDockWidget {
 public:
  TimelineDock(RigDocument& document, QWidget* parent);

  void play();
  void pause();
  bool isPlaying() const;
  void togglePlaying();

 private:
  void showTimeline();
  void showFrame();

  RigDocument& doc_;
  QComboBox* clipBox_ = nullptr;
  QPushButton* playButton_ = nullptr;
  QSlider* timeline_ = nullptr;
  QLabel* frameLabel_ = nullptr;
  QDoubleSpinBox* fpsBox_ = nullptr;
  QTimer playTimer_;
  bool updating_ = false;  // widgets being set from the document: no feedback
};

}  // namespace isoskin::ui
