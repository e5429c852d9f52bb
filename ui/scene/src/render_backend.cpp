#include "isoskin/ui/render_backend.h"

#include <cstdlib>

#include <vtkRenderWindow.h>
#include <vtkRenderingOpenGLConfigure.h>

#include "isoskin/base/error.h"

#ifdef VTK_USE_X
#include <vtkXOpenGLRenderWindow.h>
#endif
#ifdef VTK_OPENGL_HAS_OSMESA
#include <vtkOSOpenGLRenderWindow.h>
#endif
#ifdef VTK_OPENGL_HAS_EGL
#include <vtkEGLRenderWindow.h>
#endif

namespace isoskin::ui {

namespace {

bool compiled(RenderBackend b) {
  switch (b) {
    case RenderBackend::X:
#ifdef VTK_USE_X
      return true;
#else
      return false;
#endif
    case RenderBackend::OSMesa:
#ifdef VTK_OPENGL_HAS_OSMESA
      return true;
#else
      return false;
#endif
    case RenderBackend::EGL:
#ifdef VTK_OPENGL_HAS_EGL
      return true;
#else
      return false;
#endif
    case RenderBackend::Auto:
      return true;
  }
  return false;
}

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words)
    s += (s.empty() ? "" : ", ") + w;
  return s.empty() ? "none" : s;
}

}  // namespace

bool parseRenderBackend(const std::string& text, RenderBackend& backend) {
  if (text == "auto")
    backend = RenderBackend::Auto;
  else if (text == "x")
    backend = RenderBackend::X;
  else if (text == "osmesa")
    backend = RenderBackend::OSMesa;
  else if (text == "egl")
    backend = RenderBackend::EGL;
  else
    return false;
  return true;
}

const char* renderBackendName(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::Auto:
      return "auto";
    case RenderBackend::X:
      return "x";
    case RenderBackend::OSMesa:
      return "osmesa";
    case RenderBackend::EGL:
      return "egl";
  }
  return "?";
}

std::vector<std::string> availableRenderBackends() {
  std::vector<std::string> out;
  for (RenderBackend b : {RenderBackend::X, RenderBackend::OSMesa, RenderBackend::EGL})
    if (compiled(b)) out.emplace_back(renderBackendName(b));
  return out;
}

RenderBackend checkRenderBackend(RenderBackend requested) {
  const std::string option = "--rendering-backend";
  if (requested == RenderBackend::Auto) {
    if (compiled(RenderBackend::X) && haveDisplay()) return RenderBackend::X;
    if (compiled(RenderBackend::EGL)) return RenderBackend::EGL;
    if (compiled(RenderBackend::OSMesa)) return RenderBackend::OSMesa;
    throw InputError(option,
                     "no display to render on: DISPLAY is not set and this VTK build renders "
                     "only through " +
                         joined(availableRenderBackends()) +
                         " (run under xvfb-run -a, or give a VTK built with OSMesa or EGL)");
  }
  if (!compiled(requested))
    throw InputError(option, std::string("'") + renderBackendName(requested) +
                                 "' is not in this VTK build (it offers: " +
                                 joined(availableRenderBackends()) + ")");
  if (requested == RenderBackend::X && !haveDisplay())
    throw InputError(option,
                     "the X backend needs a display and DISPLAY is not set (run under "
                     "xvfb-run -a)");
  return requested;
}

vtkRenderWindow* newOffscreenWindow(RenderBackend backend, int width, int height) {
  vtkRenderWindow* window = nullptr;
  switch (backend) {
#ifdef VTK_OPENGL_HAS_OSMESA
    case RenderBackend::OSMesa:
      window = vtkOSOpenGLRenderWindow::New();
      break;
#endif
#ifdef VTK_OPENGL_HAS_EGL
    case RenderBackend::EGL:
      window = vtkEGLRenderWindow::New();
      break;
#endif
#ifdef VTK_USE_X
    case RenderBackend::X:
      window = vtkXOpenGLRenderWindow::New();
      break;
#endif
    default:
      window = vtkRenderWindow::New();
      break;
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

}  // namespace isoskin::ui
