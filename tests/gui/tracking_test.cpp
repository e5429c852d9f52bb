// QtTest of implicit skinning in tracking mode in the rig inspector (correction.mode =
// tracking): the mode is a choice of the parameters panel, a frame is tracked in a worker
// thread while the event loop goes on, the mesh shown is the core's tracked frame byte for
// byte, a jump back resumes, and a long re-track can be cancelled.

#include <cstring>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest/QtTest>

#include "gui_test_support.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/rig/pose.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"

using isoskin::test::waitForBake;
using isoskin::test::waitForTracking;
using isoskin::ui::MainWindow;
using isoskin::ui::RigDocument;

namespace {

bool sameBytes(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

}  // namespace

class TrackingTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> w;

  // The arm baked, the implicit method, tracking chosen in the parameters panel.
  void trackingArm() {
    QVERIFY(waitForBake(*w));
    w->setMethod("implicit");
    auto* mode = w->findChild<QComboBox*>("correction");
    QVERIFY(mode != nullptr);
    QCOMPARE(mode->currentText(), QString("tracking"));  // the default
    // Stateless and back: the deformer is made again each time, the fields kept. The dock
    // applies a change after a short pause (a spin box's keystrokes are one change).
    for (const auto m : {isoskin::CorrectionMode::Stateless, isoskin::CorrectionMode::Tracking}) {
      mode->setCurrentIndex(mode->findText(isoskin::correctionModeName(m)));
      QTRY_VERIFY_WITH_TIMEOUT(w->params().correction.mode == m, 5000);
      QVERIFY(waitForBake(*w));
      QVERIFY(w->hasFields());
    }
    w->setClip(w->clips().indexOf("fold"));
    QVERIFY(w->frameCount() > 40);
    QVERIFY(waitForTracking(w->document()));  // frame 0
  }

  // What the core tracks at `frame` of the document's clip, alone, with the document's fields.
  std::vector<glm::vec3> coreFrame(int frame) {
    RigDocument& doc = w->document();
    const isoskin::Rig& rig = *doc.rig();
    isoskin::ImplicitDeformer d(rig, *doc.fields(), doc.params());
    const isoskin::AnimationClip& clip = rig.clips.at(static_cast<size_t>(doc.clip()));
    const double fps = doc.fps();
    std::vector<glm::vec3> out;
    d.deformFrame(
        frame, [&](int f) { return isoskin::clipPose(rig, clip, static_cast<float>(f / fps)); },
        out);
    return out;
  }

 private slots:
  void init() {
    w = std::make_unique<MainWindow>();
    QVERIFY(isoskin::test::showWindow(*w));
  }
  void cleanup() { isoskin::test::closeWindow(w); }

  void aFrameIsTrackedInTheBackgroundAndShownAsTheCoreTracksIt() {
    trackingArm();
    RigDocument& doc = w->document();
    const auto restShown = w->sceneInput().meshes.front().positions;
    const int last = w->frameCount() - 1;
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&]() { ++ticks; });
    tick.start(10);
    QSignalSpy progress(&doc, &RigDocument::trackingStateChanged);
    w->setFrame(last);
    // setFrame returned at once: the frame is tracked in the worker, and the scene says so.
    QVERIFY(doc.isTracking());
    QCOMPARE(doc.trackingFrame(), last);
    QVERIFY2(doc.sceneNote().contains("tracking frame"), qPrintable(doc.sceneNote()));
    QVERIFY(waitForTracking(doc));
    tick.stop();
    QVERIFY2(ticks >= 5, "the event loop stalled while the frame was tracked");
    QVERIFY(progress.count() >= 1);
    QVERIFY2(doc.sceneNote().isEmpty(), qPrintable(doc.sceneNote()));
    QCOMPARE(w->sceneInput().meshes.front().label, std::string("implicit"));
    QVERIFY(!w->corrections().empty());
    const auto shown = w->sceneInput().meshes.front().positions;
    QVERIFY(sameBytes(shown, coreFrame(last)));
    QVERIFY(!sameBytes(shown, restShown));

    // A jump back resumes from a checkpoint and gives the canonical bytes again.
    w->setFrame(last / 2);
    QVERIFY(waitForTracking(doc));
    QVERIFY(sameBytes(w->sceneInput().meshes.front().positions, coreFrame(last / 2)));
    // Asking for the frame shown again (a selection, a layer) tracks nothing.
    w->selectBone(0);
    QVERIFY(!doc.isTracking());
    w->selectBone(-1);
  }

  void thePoseStepIsInTheParameters() {
    QVERIFY(waitForBake(*w));
    auto* step = w->findChild<QDoubleSpinBox*>("bind_step");
    QVERIFY(step != nullptr);
    QCOMPARE(step->value(), 2.5);  // tracking.bind_step_degrees' default
    step->setValue(10.0);
    QTRY_COMPARE_WITH_TIMEOUT(w->params().tracking.bindStepDegrees, 10.0, 5000);
    QVERIFY(waitForBake(*w));
    QVERIFY(w->hasFields());
    isoskin::ImplicitSkinningParams p = w->params();
    p.tracking.bindStepDegrees = 5.0;
    w->setParams(p);
    QCOMPARE(step->value(), 5.0);  // the panel shows parameters set elsewhere
  }

  void aLongReTrackCanBeCancelled() {
    trackingArm();
    RigDocument& doc = w->document();
    // A changed pose is another sequence: the whole clip up to the frame is tracked again.
    w->setJointRotation(w->sceneInput().bones.at(1).joint, 0.0f, 0.0f, 20.0f);
    w->setFrame(w->frameCount() - 1);
    QVERIFY(doc.isTracking());
    QTRY_VERIFY_WITH_TIMEOUT(doc.trackingPercent() > 0, 60000);
    // The cancel may come while a frame on the way runs (the rotation's frame 0, whose sub-steps
    // from the bind pose report progress) or as it finishes: either way nothing is asked again,
    // and the note names the frame asked for.
    doc.cancelTracking();
    QVERIFY(waitForTracking(doc, 30000));
    QTest::qWait(300);
    QVERIFY(!doc.isTracking());
    QVERIFY2(
        doc.sceneNote().contains(QString("tracking frame %1 cancelled").arg(w->frameCount() - 1)),
        qPrintable(doc.sceneNote()));
    // The next change asks again.
    w->setFrame(w->frameCount() - 2);
    QVERIFY(doc.isTracking());
    QVERIFY(waitForTracking(doc));
    QVERIFY(doc.sceneNote().isEmpty());
    QCOMPARE(w->sceneInput().meshes.front().label, std::string("implicit"));
    // And coming back to the cancelled frame asks for it again.
    w->setFrame(w->frameCount() - 1);
    QVERIFY(doc.isTracking());
    QVERIFY(waitForTracking(doc));
    QVERIFY2(doc.sceneNote().isEmpty(), qPrintable(doc.sceneNote()));
  }

  void playbackShowsTrackedFrames() {
    trackingArm();
    RigDocument& doc = w->document();
    w->setFrame(0);
    QVERIFY(waitForTracking(doc));
    QSignalSpy scenes(&doc, &RigDocument::sceneChanged);
    w->play();
    QTRY_VERIFY_WITH_TIMEOUT(w->frame() >= 10, 30000);
    w->pause();
    QVERIFY(waitForTracking(doc));
    // Every scene shown while playing was a tracked frame (or the frame shown so far), never
    // the base skinning.
    QVERIFY(scenes.count() >= 2);
    QCOMPARE(w->sceneInput().meshes.front().label, std::string("implicit"));
    QVERIFY(sameBytes(w->sceneInput().meshes.front().positions, coreFrame(w->frame())));
  }
};

ISOSKIN_GUI_TEST_MAIN(TrackingTest)
#include "tracking_test.moc"
