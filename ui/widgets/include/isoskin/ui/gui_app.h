#pragma once
// The GUI's entry point (app/gui/main.cpp calls it): checks for a display, sets the OpenGL
// surface format VTK needs before the QApplication exists, parses the command line, opens the
// main window on the given model or the built-in arm.
//
//   isoskin [MODEL] [--anim FILE]... [--clip C] [--frame N] [--method M] [--layers L,...]
//           [--import-memory MIB] [--import-seconds S] [--screenshot OUT.png [--size WxH]]
//
// The model is read in the background under the import limits (isoskin-cli's options and
// defaults); --clip, --frame and --bone apply once it is in place. --screenshot waits for the
// model and its fields, writes the whole window to OUT.png and quits (the README's screenshots
// are made so); a model that cannot be opened ends it with exit code 1.

namespace isoskin::ui {

int runGui(int argc, char** argv);

/// QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()): the OpenGL format
/// VTK needs. Call it before the QApplication exists (runGui does; so do the GUI tests).
void setVtkSurfaceFormat();

}  // namespace isoskin::ui
