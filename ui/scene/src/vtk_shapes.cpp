#include "vtk_shapes.h"

#include <algorithm>
#include <string>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include "isoskin/base/error.h"

namespace isoskin::ui {

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

void setColour(vtkProperty* p, const glm::vec3& c) {
  p->SetColor(c.x, c.y, c.z);
}

vtkSmartPointer<vtkPoints> makePoints(const std::vector<glm::vec3>& positions, const glm::mat4& m) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 p = transformPoint(m, positions[i]);
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  return points;
}

vtkSmartPointer<vtkPolyData> trianglePoly(vtkPoints* points, const std::vector<glm::uvec3>& tris,
                                          const char* what) {
  const auto n = static_cast<uint32_t>(points->GetNumberOfPoints());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(tris.size()),
                       3 * static_cast<vtkIdType>(tris.size()));
  for (const glm::uvec3& t : tris) {
    if (t.x >= n || t.y >= n || t.z >= n)
      throw InputError("scene", std::string(what) + ": a triangle indexes past the " +
                                    std::to_string(n) + " positions");
    const vtkIdType ids[3] = {t.x, t.y, t.z};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

vtkSmartPointer<vtkPolyData> vertexPoly(vtkPoints* points) {
  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    cells->InsertNextCell(1, &i);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(cells);
  return poly;
}

vtkSmartPointer<vtkUnsignedCharArray> colourArray(size_t n) {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return colours;
}

void setTuple(vtkUnsignedCharArray* a, size_t i, const glm::vec3& c) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(std::clamp(c.x, 0.0f, 1.0f) * 255.0f),
                                static_cast<unsigned char>(std::clamp(c.y, 0.0f, 1.0f) * 255.0f),
                                static_cast<unsigned char>(std::clamp(c.z, 0.0f, 1.0f) * 255.0f)};
  a->SetTypedTuple(static_cast<vtkIdType>(i), rgb);
}

vtkSmartPointer<vtkActor> surfaceActor(vtkPolyData* poly) {
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(poly);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(normals->GetOutput());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();
  actor->GetProperty()->SetSpecular(0.15);
  actor->GetProperty()->SetSpecularPower(20.0);
  return actor;
}

vtkSmartPointer<vtkActor> pointsActor(vtkPolyData* poly, float pixels, bool scalars) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetScalarVisibility(scalars);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetRepresentationToPoints();
  actor->GetProperty()->SetPointSize(pixels);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  return actor;
}

vtkSmartPointer<vtkActor> tubeActor(vtkPolyData* lines, float radius, int sides, bool capping) {
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(lines);
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(sides);
  tubes->SetCapping(capping);
  tubes->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(tubes->GetOutput());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkPolyData> segmentsPoly(
    const std::vector<std::pair<glm::vec3, glm::vec3>>& segs) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const auto& s : segs) {
    const vtkIdType a = points->InsertNextPoint(s.first.x, s.first.y, s.first.z);
    const vtkIdType b = points->InsertNextPoint(s.second.x, s.second.y, s.second.z);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

}  // namespace isoskin::ui
