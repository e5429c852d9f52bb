// Scene layers of the correction: the corrected mesh coloured by correction magnitude with its
// scalar bar, the stop reasons with their legend, and the highlighted vertex.
#include <algorithm>

#include <vtkFloatArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "scene_impl.h"
#include "vtk_shapes.h"

namespace isoskin::ui {

void Scene::Impl::buildCorrections() {
  const size_t n = in.meshes.empty() ? 0 : correctedPositions().size();
  if (n > 0 && in.correctionMagnitude.size() == n && primary != nullptr) {
    vtkPolyData* surface = vtkPolyDataMapper::SafeDownCast(primary->GetMapper())->GetInput();
    vtkNew<vtkPolyData> coloured;
    coloured->ShallowCopy(surface);
    vtkNew<vtkFloatArray> magnitude;
    magnitude->SetName("correction");
    magnitude->SetNumberOfTuples(static_cast<vtkIdType>(n));
    float hi = in.correctionRange;
    for (size_t i = 0; i < n; ++i) {
      magnitude->SetValue(static_cast<vtkIdType>(i), in.correctionMagnitude[i]);
      if (in.correctionRange <= 0.0f) hi = std::max(hi, in.correctionMagnitude[i]);
    }
    if (hi <= 0.0f) hi = 1.0f;
    coloured->GetPointData()->SetScalars(magnitude);
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);  // blue (none) to red (largest)
    lut->SetRange(0.0, hi);
    lut->Build();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(coloured);
    mapper->SetLookupTable(lut);
    mapper->SetScalarRange(0.0, hi);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    primaryCorrection = vtkSmartPointer<vtkActor>::New();
    primaryCorrection->SetMapper(mapper);
    primaryCorrection->GetProperty()->SetInterpolationToGouraud();
    primaryCorrection->GetProperty()->SetOpacity(in.meshOpacity);
    renderer->AddViewProp(primaryCorrection);
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(lut);
    bar->SetTitle("|correction|");
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%.3g");
    bar->SetMaximumWidthInPixels(90);
    bar->SetPosition(0.85, 0.08);
    bar->SetWidth(0.1);
    bar->SetHeight(0.72);
    bar->GetTitleTextProperty()->SetFontSize(12);
    bar->GetLabelTextProperty()->SetFontSize(11);
    bar->UnconstrainedFontSizeOn();
    add(Layer::Correction, bar);
  }
  if (n > 0 && in.stopReasons.size() == n) {
    glm::mat4 shift(1.0f);
    shift[3] = glm::vec4(primaryOffset, 1.0f);
    vtkSmartPointer<vtkPolyData> poly = vertexPoly(makePoints(correctedPositions(), shift));
    vtkSmartPointer<vtkUnsignedCharArray> rgb = colourArray(n);
    for (size_t i = 0; i < n; ++i)
      setTuple(rgb, i, stopReasonColour(in.stopReasons[i]));
    poly->GetPointData()->SetScalars(rgb);
    add(Layer::StopReasons, pointsActor(poly, 5.0f, true));
    vtkNew<vtkLegendBoxActor> legend;
    legend->SetNumberOfEntries(kStopReasonCount);
    vtkNew<vtkSphereSource> symbol;
    symbol->Update();
    for (int r = 0; r < kStopReasonCount; ++r) {
      const glm::vec3 c = stopReasonColour(static_cast<StopReason>(r));
      double rgbd[3] = {c.x, c.y, c.z};
      legend->SetEntry(r, symbol->GetOutput(), stopReasonLabel(static_cast<StopReason>(r)).c_str(),
                       rgbd);
    }
    legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPositionCoordinate()->SetValue(0.01, 0.01);
    legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPosition2Coordinate()->SetValue(0.28, 0.22);
    legend->UseBackgroundOn();
    legend->SetBackgroundColor(0.15, 0.15, 0.18);
    add(Layer::StopReasons, legend);
  }
  if (in.highlightedVertex >= 0 && static_cast<size_t>(in.highlightedVertex) < n) {
    const glm::vec3 p =
        correctedPositions()[static_cast<size_t>(in.highlightedVertex)] + primaryOffset;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(p.x, p.y, p.z);
    sphere->SetRadius(0.015 * diag);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> mark;
    mark->SetMapper(mapper);
    setColour(mark->GetProperty(), {1.0f, 0.0f, 1.0f});
    overlay->AddViewProp(mark);
  }
}

}  // namespace isoskin::ui
