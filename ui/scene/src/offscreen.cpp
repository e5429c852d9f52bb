#include "isoskin/ui/offscreen.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include "isoskin/base/error.h"

namespace isoskin::ui {

namespace {

bool readable(const std::string& path) {
  return std::ifstream(path, std::ios::binary).good();
}

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  if (!readable(path)) throw InputError(path, "no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throw InputError(path, "not a PNG image");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  if (image == nullptr || image->GetNumberOfPoints() == 0)
    throw InputError(path, "cannot read the PNG image");
  return image;
}

void writePng(vtkImageData* image, const std::string& path) {
  // vtkPNGWriter reports failure only through its error flag: check that the file can be made.
  if (!std::ofstream(path, std::ios::binary).good())
    throw InputError(path, "cannot create the output file");
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0) throw InputError(path, "cannot write the PNG image");
}

// Channel c of pixel (x, y) as 0..255, treating grey and grey+alpha images as RGB.
int channel(vtkImageData* image, int x, int y, int c) {
  const int comps = image->GetNumberOfScalarComponents();
  const int cc = comps >= 3 ? c : 0;
  return static_cast<int>(image->GetScalarComponentAsDouble(x, y, 0, cc));
}

}  // namespace

ImageSize parseImageSize(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 ||
      h > 8192)
    throw InputError(option, "expected WIDTHxHEIGHT (16 to 8192 each), got '" + text + "'");
  return {w, h};
}

void writeWindowPng(vtkRenderWindow* window, const std::string& path) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  writePng(grab->GetOutput(), path);
}

void renderScenePng(Scene& scene, ImageSize size, RenderBackend backend, const std::string& path,
                    bool frame) {
  const RenderBackend use = checkRenderBackend(backend);
  vtkSmartPointer<vtkRenderWindow> window =
      vtkSmartPointer<vtkRenderWindow>::Take(newOffscreenWindow(use, size.width, size.height));
  scene.attach(window);
  if (frame) scene.frameCamera();
  window->Render();
  writeWindowPng(window, path);
  scene.attach(nullptr);
}

ImageComparison compareImages(const std::string& actualPath, const std::string& referencePath,
                              const std::string& diffPath, int tolerance) {
  vtkSmartPointer<vtkImageData> actual = readPng(actualPath);
  vtkSmartPointer<vtkImageData> ref = readPng(referencePath);
  ImageComparison result;
  int dims[3], rdims[3];
  actual->GetDimensions(dims);
  ref->GetDimensions(rdims);
  result.width = dims[0];
  result.height = dims[1];
  result.refWidth = rdims[0];
  result.refHeight = rdims[1];
  result.sameSize = dims[0] == rdims[0] && dims[1] == rdims[1];
  if (!result.sameSize) return result;

  vtkNew<vtkImageData> diff;
  diff->SetDimensions(dims[0], dims[1], 1);
  diff->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(diff->GetScalarPointer());
  size_t differing = 0;
  int maxDiff = 0;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      int d = 0, grey = 0;
      for (int c = 0; c < 3; ++c) {
        const int r = channel(ref, x, y, c);
        d = std::max(d, std::abs(channel(actual, x, y, c) - r));
        grey += r;
      }
      maxDiff = std::max(maxDiff, d);
      unsigned char* px = out + 3 * (static_cast<size_t>(y) * dims[0] + x);
      if (d > tolerance) {
        ++differing;
        px[0] = 255;
        px[1] = px[2] = static_cast<unsigned char>(std::max(0, 160 - d));
      } else {
        px[0] = px[1] = px[2] = static_cast<unsigned char>(grey / 3 / 3);
      }
    }
  }
  result.maxDifference = maxDiff;
  result.differingFraction =
      static_cast<double>(differing) / (static_cast<double>(dims[0]) * dims[1]);
  if (!diffPath.empty()) writePng(diff, diffPath);
  return result;
}

std::string diffPathFor(const std::string& outputPath) {
  const std::string ext = ".png";
  if (outputPath.size() > ext.size() &&
      outputPath.compare(outputPath.size() - ext.size(), ext.size(), ext) == 0)
    return outputPath.substr(0, outputPath.size() - ext.size()) + ".diff.png";
  return outputPath + ".diff.png";
}

}  // namespace isoskin::ui
