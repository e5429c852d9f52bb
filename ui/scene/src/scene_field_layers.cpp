// Scene layers of the fields: per-bone iso-surfaces, HRBF samples with their normals, and the
// culling regions (each bone's kept slab and the culled vertices).
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "scene_impl.h"
#include "vtk_shapes.h"

namespace isoskin::ui {

namespace {

const glm::vec3 kCulled{0.95f, 0.10f, 0.10f};

}  // namespace

void Scene::Impl::buildFields() {
  for (const BoneSurface& s : in.isoSurfaces) {
    if (!showBone(s.bone) || s.mesh.positions.empty()) continue;
    vtkSmartPointer<vtkPolyData> poly =
        trianglePoly(makePoints(s.mesh.positions, s.transform), s.mesh.triangles, "iso-surface");
    vtkSmartPointer<vtkActor> actor = surfaceActor(poly);
    setColour(actor->GetProperty(), boneColour(s.bone));
    actor->GetProperty()->SetOpacity(in.isoOpacity);
    // The surface lies on the skin over most of the bone: drawn a little nearer the camera so
    // it tints the skin evenly instead of fighting it for depth.
    actor->GetMapper()->SetResolveCoincidentTopologyToPolygonOffset();
    vtkMapper::SafeDownCast(actor->GetMapper())
        ->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -40.0);
    add(Layer::IsoSurfaces, actor);
  }
  std::vector<glm::vec3> points;
  std::vector<glm::vec3> colours;
  std::vector<std::pair<glm::vec3, glm::vec3>> normals;
  for (const BoneSamples& s : in.samples) {
    if (!showBone(s.bone)) continue;
    const glm::mat3 rot(s.transform);
    for (size_t i = 0; i < s.points.size(); ++i) {
      const glm::vec3 p = transformPoint(s.transform, s.points[i]);
      points.push_back(p);
      colours.push_back(boneColour(s.bone));
      if (i < s.normals.size()) {
        glm::vec3 n = rot * s.normals[i];
        if (glm::length(n) > 0.0f) n = glm::normalize(n);
        normals.emplace_back(p, p + 0.04f * diag * n);
      }
    }
  }
  if (!points.empty()) {
    vtkSmartPointer<vtkPolyData> poly = vertexPoly(makePoints(points));
    vtkSmartPointer<vtkUnsignedCharArray> rgb = colourArray(points.size());
    for (size_t i = 0; i < colours.size(); ++i)
      setTuple(rgb, i, colours[i]);
    poly->GetPointData()->SetScalars(rgb);
    add(Layer::Samples, pointsActor(poly, 7.0f, true));
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(segmentsPoly(normals));
    vtkNew<vtkActor> lines;
    lines->SetMapper(mapper);
    setColour(lines->GetProperty(), {1.0f, 1.0f, 0.6f});
    lines->GetProperty()->SetLineWidth(2.0f);
    lines->GetProperty()->LightingOff();
    add(Layer::Samples, lines);
  }
}

void Scene::Impl::buildCulling() {
  std::vector<glm::vec3> culled;
  const std::vector<glm::vec3>* mesh = in.meshes.empty() ? nullptr : &in.meshes.front().positions;
  for (const BoneCulling& c : in.culling) {
    if (!showBone(c.bone)) continue;
    const glm::vec3 axis = c.end - c.start;
    if (glm::length(axis) > 0.0f && c.radius > 0.0f && c.tStart < c.tEnd) {
      const glm::vec3 a = c.start + c.tStart * axis, b = c.start + c.tEnd * axis;
      vtkSmartPointer<vtkActor> slab =
          tubeActor(segmentsPoly({{a, b}}), 1.04f * c.radius, 32, true);
      setColour(slab->GetProperty(), boneColour(c.bone));
      slab->GetProperty()->SetOpacity(0.35);
      add(Layer::Culling, slab);
    }
    if (mesh != nullptr)
      for (uint32_t v : c.culledVertices)
        if (v < mesh->size()) culled.push_back((*mesh)[v]);
  }
  if (!culled.empty()) {
    vtkSmartPointer<vtkActor> dots = pointsActor(vertexPoly(makePoints(culled)), 6.0f, false);
    setColour(dots->GetProperty(), kCulled);
    add(Layer::Culling, dots);
  }
}

}  // namespace isoskin::ui
