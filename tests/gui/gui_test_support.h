#pragma once
// What the GUI tests share: their work folder, showing and closing the window, waiting for an
// import, a bake or the tracking of a frame, and main().

#include <memory>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSignalSpy>
#include <QtTest/QtTest>

#include "isoskin/ui/gui_app.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"

namespace isoskin::test {

/// The test's own folder (ISOSKIN_TEST_WORK, set by run_gui_test.cmake), else the temp folder.
inline QString workDir() {
  const QByteArray w = qgetenv("ISOSKIN_TEST_WORK");
  return w.isEmpty() ? QDir::tempPath() : QString::fromLocal8Bit(w);
}

/// Shows `w` at 1200 x 800; true once it is on the screen.
inline bool showWindow(ui::MainWindow& w) {
  w.resize(1200, 800);
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

/// Closes the error dialog a test left open, then the window.
inline void closeWindow(std::unique_ptr<ui::MainWindow>& w) {
  if (w && w->errorDialog() != nullptr) w->errorDialog()->close();
  w.reset();
}

/// Waits up to `ms` for a running bake to end; true when none runs then. Without a bake
/// running, true when the fields exist.
inline bool waitForBake(ui::MainWindow& w, int ms = 120000) {
  if (!w.isBaking()) return w.hasFields();
  QSignalSpy spy(&w, &ui::MainWindow::bakeFinished);
  QElapsedTimer t;
  t.start();
  while (w.isBaking() && t.elapsed() < ms)
    spy.wait(200);
  return !w.isBaking();
}

/// Waits up to `ms` for the import started by openFile to end; true when its model is in place.
inline bool waitForImport(ui::MainWindow& w, int ms = 60000) {
  QSignalSpy spy(&w, &ui::MainWindow::importFinished);
  QElapsedTimer t;
  t.start();
  while (w.isImporting() && t.elapsed() < ms)
    spy.wait(200);
  return !spy.isEmpty() && spy.last().at(0).toBool();
}

/// Waits up to `ms` for the document to have no frame left to track (correction.mode tracking,
/// the default, tracks the implicit mesh in a worker thread); true then.
inline bool waitForTracking(ui::RigDocument& doc, int ms = 120000) {
  QElapsedTimer t;
  t.start();
  while (doc.isTracking() && t.elapsed() < ms)
    QTest::qWait(20);
  return !doc.isTracking();
}

}  // namespace isoskin::test

/// main() of a GUI test: VTK's surface format, then the QApplication with the tests' settings
/// name, then the QtTest class.
#define ISOSKIN_GUI_TEST_MAIN(TestClass)               \
  int main(int argc, char** argv) {                    \
    isoskin::ui::setVtkSurfaceFormat();                \
    QApplication app(argc, argv);                      \
    QApplication::setOrganizationName("isoskin-test"); \
    QApplication::setApplicationName("isoskin-test");  \
    TestClass test;                                    \
    return QTest::qExec(&test, argc, argv);            \
  }
