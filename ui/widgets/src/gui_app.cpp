#include "isoskin/ui/gui_app.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>

#include "import_limits_settings.h"
#include "isoskin/base/error.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

namespace {

// Qt's xcb platform aborts without a display: say so plainly first.
bool haveDisplay(int argc, char** argv) {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform != nullptr && std::string(platform).rfind("xcb", 0) != 0) return true;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "-platform") return true;
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d != nullptr && *d != '\0') || (w != nullptr && *w != '\0');
}

// `text` as a number within [low, high].
bool numberIn(const QString& text, double low, double high, double& value) {
  bool ok = false;
  value = text.toDouble(&ok);
  return ok && value >= low && value <= high;
}

}  // namespace

void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

int runGui(int argc, char** argv) {
  if (!haveDisplay(argc, argv)) {
    std::fprintf(stderr,
                 "isoskin: no display (DISPLAY is not set): the rig inspector needs one. Run it "
                 "under xvfb-run -a, or use isoskin-cli render for images without a display.\n");
    return 1;
  }
  // VTK's OpenGL needs this format on every QOpenGLWidget, set before the QApplication exists.
  setVtkSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("isoskin");
  QApplication::setApplicationName("isoskin");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("isoskin rig inspector: implicit skinning of rigged characters");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("MODEL", "Model (.gltf, .glb, .fbx, .dae) or 'default'");
  const QCommandLineOption anim("anim", "Animation file bound to the model by joint name.", "FILE");
  const QCommandLineOption clip("clip", "Clip name or index.", "C");
  const QCommandLineOption frame("frame", "Frame of the clip.", "N");
  const QCommandLineOption method(
      "method", "implicit, lbs, dqs, deltamush, lbs|dqs, lbs|implicit or dqs|implicit.", "M");
  const QCommandLineOption layers("layers", "Comma-separated layers to show.", "LIST");
  const QCommandLineOption bone("bone", "Isolate this bone.", "NAME");
  const QCommandLineOption shot("screenshot", "Write the window to OUT.png once baked, then quit.",
                                "OUT.png");
  const QCommandLineOption size("size", "Window size for --screenshot.", "WxH", "1280x800");
  const QCommandLineOption paramsFile(
      "params", "Implicit-skinning parameters (JSON, as isoskin-cli's), as if set in Parameters.",
      "FILE");
  const QCommandLineOption importMemory("import-memory",
                                        "Memory a model import may take, MiB, for this session "
                                        "(default: as set in File > Import limits, "
                                        "else 4096, or half the RAM when less).",
                                        "MIB");
  const QCommandLineOption importSeconds(
      "import-seconds",
      "CPU seconds a model import may take, for this session (wall clock: 1.5 times that; "
      "default: as set in File > Import limits, else 120).",
      "S");
  for (const QCommandLineOption& o : {anim, clip, frame, method, layers, bone, shot, size,
                                      paramsFile, importMemory, importSeconds})
    parser.addOption(o);
  parser.process(app);

  // The same bounds as isoskin-cli's options; checked before the window opens.
  double memoryMiB = 0.0, seconds = 0.0;
  if (parser.isSet(importMemory) &&
      !numberIn(parser.value(importMemory), kMinImportMiB, kMaxImportMiB, memoryMiB)) {
    std::fprintf(stderr, "isoskin: --import-memory: a number of MiB from %d to %d\n", kMinImportMiB,
                 kMaxImportMiB);
    return 1;
  }
  if (parser.isSet(importSeconds) &&
      !numberIn(parser.value(importSeconds), kMinImportSeconds, kMaxImportSeconds, seconds)) {
    std::fprintf(stderr, "isoskin: --import-seconds: a number of seconds from %g to %g\n",
                 kMinImportSeconds, kMaxImportSeconds);
    return 1;
  }

  // The options that need no model are checked before the window opens, as isoskin-cli does.
  auto refuse = [](const std::string& message) {
    std::fprintf(stderr, "isoskin: %s\n", message.c_str());
    return 1;
  };
  if (parser.isSet(method) && !RigDocument::methods().contains(parser.value(method)))
    return refuse("--method: '" + parser.value(method).toStdString() + "' is not one of " +
                  RigDocument::methods().join(", ").toStdString());
  for (const QString& name : parser.value(layers).split(',', Qt::SkipEmptyParts)) {
    Layer l;
    if (!parseLayer(name.toStdString(), l))
      return refuse("--layers: unknown layer '" + name.toStdString() + "'");
  }
  int width = 0, height = 0;
  {
    const QStringList wh = parser.value(size).split('x');
    bool okW = false, okH = false;
    if (wh.size() == 2) {
      width = wh[0].toInt(&okW);
      height = wh[1].toInt(&okH);
    }
    if (!okW || !okH || width < 1 || height < 1 || width > 16384 || height > 16384)
      return refuse("--size: '" + parser.value(size).toStdString() +
                    "': expected WIDTHxHEIGHT, each from 1 to 16384");
  }
  try {
    if (parser.isSet(frame)) parseFrame(parser.value(frame).toStdString(), 0);
  } catch (const InputError& e) {
    return refuse(e.what());
  }

  ImplicitSkinningParams params;
  if (parser.isSet(paramsFile)) {
    try {
      params = loadParams(parser.value(paramsFile).toStdString());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "isoskin: %s\n", e.what());
      return 1;
    }
  }

  MainWindow window;
  if (parser.isSet(paramsFile)) window.setParams(params);
  // The options replace the kept limits (File > Import limits) for this session only.
  ImportLimits limits = window.document().importLimits();
  if (parser.isSet(importMemory)) limits.memoryBytes = static_cast<uint64_t>(memoryMiB * 1048576.0);
  if (parser.isSet(importSeconds)) limits.setSeconds(seconds);
  window.document().setImportLimits(limits);
  if (parser.isSet(method)) window.setMethod(parser.value(method));
  if (parser.isSet(layers)) {
    for (size_t l = 0; l < kLayerCount; ++l)
      window.layerAction(static_cast<Layer>(l))->setChecked(false);
    for (const QString& name : parser.value(layers).split(',', Qt::SkipEmptyParts)) {
      Layer l;
      if (parseLayer(name.toStdString(), l)) window.layerAction(l)->setChecked(true);
    }
  }
  // The clip, frame and bone are the model's: chosen once it is in place. Returns what is
  // wrong with them, or nothing.
  auto chooseInModel = [&]() -> std::string {
    const std::shared_ptr<const Rig> rig = window.document().rig();
    if (parser.isSet(clip)) {
      const std::string c = parser.value(clip).toStdString();
      const int index = rig ? rig->findClip(c) : -1;
      if (index < 0)
        return "--clip: the model has " + (rig ? rig->missingClip(c) : "no clip '" + c + "'");
      window.setClip(index);
    }
    if (parser.isSet(frame)) {
      if (window.clips().isEmpty()) return "--frame: the model has no clip";
      window.setFrame(parseFrame(parser.value(frame).toStdString(), window.frameCount() - 1));
    }
    if (parser.isSet(bone)) {
      const SceneInput& in = window.sceneInput();
      int found = -1;
      for (size_t b = 0; b < in.bones.size(); ++b)
        if (QString::fromStdString(in.bones[b].name) == parser.value(bone))
          found = static_cast<int>(b);
      if (found < 0)
        return "--bone: the model has no bone '" + parser.value(bone).toStdString() + "'";
      window.selectBone(found);
    }
    return {};
  };
  const QStringList positional = parser.positionalArguments();
  if (!positional.isEmpty() && positional.front() != "default") {
    auto once = std::make_shared<QMetaObject::Connection>();
    *once = QObject::connect(&window, &MainWindow::modelLoaded, &app, [&, once]() {
      QObject::disconnect(*once);
      const std::string wrong = chooseInModel();
      if (wrong.empty()) return;
      refuse(wrong);
      app.exit(1);
    });
    window.openFile(positional.front(), parser.values(anim));
  } else {
    const std::string wrong = chooseInModel();
    if (!wrong.empty()) return refuse(wrong);
  }

  if (parser.isSet(shot)) {
    window.resize(width, height);
    const QString out = parser.value(shot);
    int rc = 1;
    bool taking = false, taken = false;
    auto take = [&]() {
      if (taking) return;
      taking = true;
      QTimer::singleShot(300, &app, [&]() {
        auto grab = [&]() {
          if (taken) return;
          taken = true;
          window.frameModel();
          QApplication::processEvents();
          rc = window.grab().save(out) ? 0 : 1;
          std::fprintf(rc == 0 ? stdout : stderr, "%s %s\n", rc == 0 ? "wrote" : "cannot write",
                       out.toLocal8Bit().constData());
          app.quit();
        };
        window.setFrame(window.frame());  // the corrections of the shown frame
        RigDocument& doc = window.document();
        if (!doc.isTracking()) return grab();
        // Under tracking, once the shown frame is tracked.
        QObject::connect(&doc, &RigDocument::trackingStateChanged, &app, [&doc, grab]() {
          if (!doc.isTracking()) grab();
        });
      });
    };
    // The bake of the model asked for: the arm's may end while the file is read.
    QObject::connect(&window, &MainWindow::bakeFinished, &app, [&](bool) {
      if (!window.isImporting()) take();
    });
    QObject::connect(&window, &MainWindow::importFinished, &app, [&](bool ok) {
      if (ok) return;
      const QMessageBox* error = window.errorDialog();
      std::fprintf(stderr, "isoskin: %s\n",
                   error != nullptr ? error->text().toLocal8Bit().constData() : "not opened");
      app.exit(1);
    });
    if (!window.isImporting() && !window.isBaking()) take();
    window.show();
    const int exit = app.exec();
    return exit != 0 ? exit : rc;
  }
  window.show();
  return app.exec();
}

}  // namespace isoskin::ui
