#include "isoskin/ui/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include "isoskin/base/error.h"

namespace isoskin::ui {

namespace {

const glm::vec3 kSkin{0.86f, 0.80f, 0.72f};
const glm::vec3 kBackground{0.32f, 0.34f, 0.40f};
const glm::vec3 kCulled{0.95f, 0.10f, 0.10f};

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool valid() const { return lo.x <= hi.x; }
  float diagonal() const { return valid() ? glm::distance(lo, hi) : 1.0f; }
  void toVtk(double b[6], float margin) const {
    for (int i = 0; i < 3; ++i) {
      b[2 * i] = valid() ? lo[i] - margin : -1.0;
      b[2 * i + 1] = valid() ? hi[i] + margin : 1.0;
    }
  }
};

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

void setColour(vtkProperty* p, const glm::vec3& c) {
  p->SetColor(c.x, c.y, c.z);
}

vtkSmartPointer<vtkPoints> makePoints(const std::vector<glm::vec3>& positions,
                                      const glm::mat4& m = glm::mat4(1.0f)) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 p = apply(m, positions[i]);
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

// A smooth-shaded surface: point normals without splitting, so point data stays aligned.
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

}  // namespace

struct Scene::Impl {
  SceneInput in;
  LayerSet layers = LayerSet::defaults();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> overlay;  // layer 1: the skeleton and the highlight, never hidden
  vtkRenderWindow* window = nullptr;
  std::array<std::vector<vtkSmartPointer<vtkProp>>, kLayerCount> props;
  vtkSmartPointer<vtkActor> primary;  // meshes[0]: shown with the mesh or the correction layer
  vtkSmartPointer<vtkActor> primaryCorrection;  // the same surface coloured by magnitude
  Box box;
  float diag = 1.0f;

  Impl() {
    renderer->SetBackground(kBackground.x, kBackground.y, kBackground.z);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
    overlay->SetLayer(1);
    overlay->SetActiveCamera(renderer->GetActiveCamera());
    overlay->InteractiveOff();
  }

  void add(Layer layer, vtkProp* prop, bool onTop = false) {
    props[static_cast<size_t>(layer)].emplace_back(prop);
    (onTop ? overlay.Get() : renderer.Get())->AddViewProp(prop);
  }

  bool showBone(int bone) const { return in.selectedBone < 0 || bone == in.selectedBone; }

  // Screen-right direction of the camera hints (where side-by-side meshes go).
  glm::vec3 rightAxis() const {
    glm::vec3 d = in.viewDirection, u = in.viewUp;
    if (glm::length(d) == 0.0f) d = {0, 0, -1};
    if (glm::length(u) == 0.0f) u = {0, 1, 0};
    const glm::vec3 r = glm::cross(d, u);
    return glm::length(r) > 0.0f ? glm::normalize(r) : glm::vec3(1, 0, 0);
  }

  void rebuild();
  void buildMeshes();
  void buildSkeleton();
  void buildFields();
  void buildCulling();
  void buildCorrections();
  void applyVisibility();
  void updateClipping() {
    double b[6];
    box.toVtk(b, 0.1f * diag);
    renderer->ResetCameraClippingRange(b);
  }
};

void Scene::Impl::rebuild() {
  renderer->RemoveAllViewProps();
  overlay->RemoveAllViewProps();
  for (auto& p : props)
    p.clear();
  primary = primaryCorrection = nullptr;
  box = Box();
  for (const MeshInstance& m : in.meshes) {
    if (m.positions.size() != (in.meshes.front().positions.size()))
      throw InputError("scene", "mesh '" + m.label + "' has another vertex count");
  }
  if (!in.meshes.empty())
    for (const glm::vec3& p : in.meshes.front().positions)
      box.add(p);
  for (const glm::vec3& p : in.skeleton.positions)
    box.add(p);
  for (const BoneSurface& s : in.isoSurfaces)
    for (const glm::vec3& p : s.mesh.positions)
      box.add(apply(s.transform, p));
  diag = box.diagonal();
  buildMeshes();
  buildSkeleton();
  buildFields();
  buildCulling();
  buildCorrections();
  applyVisibility();
  updateClipping();
}

void Scene::Impl::buildMeshes() {
  if (in.meshes.empty()) return;
  const glm::vec3 right = rightAxis();
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const glm::vec3& p : in.meshes.front().positions) {
    lo = std::min(lo, glm::dot(p, right));
    hi = std::max(hi, glm::dot(p, right));
  }
  const float width = hi - lo;
  const glm::vec3 up =
      glm::length(in.viewUp) > 0.0f ? glm::normalize(in.viewUp) : glm::vec3(0, 1, 0);
  for (size_t i = 0; i < in.meshes.size(); ++i) {
    const MeshInstance& m = in.meshes[i];
    const glm::vec3 offset = right * (1.25f * width * static_cast<float>(i));
    glm::mat4 shift(1.0f);
    shift[3] = glm::vec4(offset, 1.0f);
    vtkSmartPointer<vtkPoints> points = makePoints(m.positions, shift);
    vtkSmartPointer<vtkPolyData> poly = trianglePoly(points, in.triangles, "skinned mesh");
    Box own;
    for (const glm::vec3& p : m.positions)
      own.add(p + offset);
    box.add(own.lo);
    box.add(own.hi);
    vtkSmartPointer<vtkActor> actor = surfaceActor(poly);
    setColour(actor->GetProperty(), kSkin);
    actor->GetProperty()->SetOpacity(in.meshOpacity);
    if (i == 0) {
      primary = actor;
      renderer->AddViewProp(actor);
    } else {
      add(Layer::Mesh, actor);
    }
    if (in.meshes.size() > 1 && !m.label.empty()) {
      vtkNew<vtkBillboardTextActor3D> label;
      label->SetInput(m.label.c_str());
      const glm::vec3 centre = 0.5f * (own.lo + own.hi);
      float top = -std::numeric_limits<float>::max();
      for (const glm::vec3& p : m.positions)
        top = std::max(top, glm::dot(p + offset, up));
      const glm::vec3 at = centre + up * (top - glm::dot(centre, up) + 0.06f * diag);
      label->SetPosition(at.x, at.y, at.z);
      label->GetTextProperty()->SetFontSize(20);
      label->GetTextProperty()->SetJustificationToCentered();
      label->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
      add(Layer::Mesh, label);
    }
  }
}

void Scene::Impl::buildSkeleton() {
  const SkeletonInput& s = in.skeleton;
  if (s.positions.empty()) return;
  std::vector<std::pair<glm::vec3, glm::vec3>> segs;
  for (size_t j = 0; j < s.positions.size(); ++j) {
    const int p = j < s.parents.size() ? s.parents[j] : -1;
    if (p >= 0 && static_cast<size_t>(p) < s.positions.size())
      segs.emplace_back(s.positions[static_cast<size_t>(p)], s.positions[j]);
  }
  if (!segs.empty()) {
    vtkSmartPointer<vtkActor> bones = tubeActor(segmentsPoly(segs), 0.005f * diag, 10, false);
    setColour(bones->GetProperty(), {0.95f, 0.95f, 0.95f});
    add(Layer::Skeleton, bones, true);
  }
  vtkSmartPointer<vtkPoints> points = makePoints(s.positions);
  vtkNew<vtkPolyData> joints;
  joints->SetPoints(points);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.012 * diag);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(joints);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  glyphs->ScalarVisibilityOff();
  vtkNew<vtkActor> jointActor;
  jointActor->SetMapper(glyphs);
  setColour(jointActor->GetProperty(), {1.0f, 0.80f, 0.25f});
  add(Layer::Skeleton, jointActor, true);
  // The selected bone, drawn thicker.
  if (in.selectedBone >= 0 && static_cast<size_t>(in.selectedBone) < in.bones.size()) {
    const BoneInfo& b = in.bones[static_cast<size_t>(in.selectedBone)];
    vtkSmartPointer<vtkActor> sel =
        tubeActor(segmentsPoly({{b.start, b.end}}), 0.01f * diag, 12, true);
    setColour(sel->GetProperty(), boneColour(in.selectedBone));
    add(Layer::Skeleton, sel, true);
  }
}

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
      const glm::vec3 p = apply(s.transform, s.points[i]);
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

void Scene::Impl::buildCorrections() {
  const size_t n = in.meshes.empty() ? 0 : in.meshes.front().positions.size();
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
    vtkSmartPointer<vtkPolyData> poly = vertexPoly(makePoints(in.meshes.front().positions));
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
    const glm::vec3 p = in.meshes.front().positions[static_cast<size_t>(in.highlightedVertex)];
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

void Scene::Impl::applyVisibility() {
  for (size_t l = 0; l < kLayerCount; ++l)
    for (auto& p : props[l])
      p->SetVisibility(layers.on[l]);
  const bool correction = layers[Layer::Correction] && primaryCorrection != nullptr;
  if (primary != nullptr) primary->SetVisibility(layers[Layer::Mesh] && !correction);
  if (primaryCorrection != nullptr) primaryCorrection->SetVisibility(correction);
}

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() {
  attach(nullptr);
}

void Scene::setInput(SceneInput input) {
  impl_->in = std::move(input);
  impl_->rebuild();
}

const SceneInput& Scene::input() const {
  return impl_->in;
}

void Scene::setLayers(const LayerSet& layers) {
  impl_->layers = layers;
  impl_->applyVisibility();
}

void Scene::setLayerVisible(Layer layer, bool visible) {
  impl_->layers.set(layer, visible);
  impl_->applyVisibility();
}

const LayerSet& Scene::layers() const {
  return impl_->layers;
}

void Scene::setSelectedBone(int bone) {
  if (bone == impl_->in.selectedBone) return;
  impl_->in.selectedBone = bone;
  impl_->rebuild();
}

void Scene::setHighlightedVertex(int vertex) {
  if (vertex == impl_->in.highlightedVertex) return;
  impl_->in.highlightedVertex = vertex;
  impl_->rebuild();
}

void Scene::frameCamera() {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  glm::vec3 d = impl_->in.viewDirection, u = impl_->in.viewUp;
  if (glm::length(d) == 0.0f) d = {0, 0, -1};
  if (glm::length(u) == 0.0f) u = {0, 1, 0};
  d = glm::normalize(d);
  u = glm::normalize(u - glm::dot(u, d) * d);
  const glm::vec3 r = glm::cross(d, u);
  const Box& box = impl_->box;
  const glm::vec3 lo = box.valid() ? box.lo : glm::vec3(-1.0f),
                  hi = box.valid() ? box.hi : glm::vec3(1.0f);
  const glm::vec3 c = 0.5f * (lo + hi);
  // The box's half extents across the view (right, up) and along it.
  float wr = 0.0f, wu = 0.0f, wd = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    wr = std::max(wr, std::abs(glm::dot(p - c, r)));
    wu = std::max(wu, std::abs(glm::dot(p - c, u)));
    wd = std::max(wd, std::abs(glm::dot(p - c, d)));
  }
  double aspect = 4.0 / 3.0;
  if (impl_->window != nullptr) {
    const int* size = impl_->window->GetSize();
    if (size[0] > 0 && size[1] > 0) aspect = static_cast<double>(size[0]) / size[1];
  }
  const double angle = 30.0;
  const double t = std::tan(0.5 * angle * 3.14159265358979 / 180.0);
  const double margin = 1.12;
  const double dist = wd + margin * std::max(wu / t, wr / (t * aspect)) + 1e-6 * impl_->diag;
  cam->SetViewAngle(angle);
  cam->SetFocalPoint(c.x, c.y, c.z);
  cam->SetPosition(c.x - dist * d.x, c.y - dist * d.y, c.z - dist * d.z);
  cam->SetViewUp(u.x, u.y, u.z);
  impl_->updateClipping();
}

int Scene::pickVertex(double x, double y) {
  Impl& m = *impl_;
  if (m.in.meshes.empty()) return -1;
  vtkActor* target = (m.primaryCorrection != nullptr && m.primaryCorrection->GetVisibility())
                         ? m.primaryCorrection.Get()
                         : m.primary.Get();
  if (target == nullptr) return -1;
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.002);
  picker->PickFromListOn();
  picker->AddPickList(target);
  if (picker->Pick(x, y, 0.0, m.renderer) == 0 || picker->GetCellId() < 0) return -1;
  double world[3];
  picker->GetPickPosition(world);
  const glm::vec3 hit(world[0], world[1], world[2]);
  const std::vector<glm::vec3>& pos = m.in.meshes.front().positions;
  const glm::uvec3 tri = m.in.triangles.at(static_cast<size_t>(picker->GetCellId()));
  int best = -1;
  float bestDist = std::numeric_limits<float>::max();
  for (int k = 0; k < 3; ++k) {
    const uint32_t v = tri[k];
    if (v >= pos.size()) continue;
    const float dv = glm::distance(pos[v], hit);
    if (dv < bestDist) {
      bestDist = dv;
      best = static_cast<int>(v);
    }
  }
  return best;
}

bool Scene::vertexDisplayPosition(int vertex, double& x, double& y) {
  Impl& m = *impl_;
  if (m.in.meshes.empty() || vertex < 0 ||
      static_cast<size_t>(vertex) >= m.in.meshes.front().positions.size())
    return false;
  const glm::vec3 p = m.in.meshes.front().positions[static_cast<size_t>(vertex)];
  m.renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
  m.renderer->WorldToDisplay();
  double out[3];
  m.renderer->GetDisplayPoint(out);
  x = out[0];
  y = out[1];
  return true;
}

void Scene::attach(vtkRenderWindow* window) {
  if (impl_->window == window) return;
  if (impl_->window != nullptr) {
    impl_->window->RemoveRenderer(impl_->overlay);
    impl_->window->RemoveRenderer(impl_->renderer);
  }
  impl_->window = window;
  if (window != nullptr) {
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(impl_->renderer);
    window->AddRenderer(impl_->overlay);
  }
}

vtkRenderer* Scene::renderer() {
  return impl_->renderer;
}

}  // namespace isoskin::ui
