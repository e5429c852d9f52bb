// Scene layers of the rig: the skinned meshes (side by side, labelled) and the skeleton.
#include <algorithm>
#include <limits>

#include <vtkBillboardTextActor3D.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include "scene_impl.h"
#include "vtk_shapes.h"

namespace isoskin::ui {

namespace {

const glm::vec3 kSkin{0.86f, 0.80f, 0.72f};

}  // namespace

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
    if (i == correctedIndex()) {
      primary = actor;
      primaryOffset = offset;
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
      box.add(at + up * (0.05f * diag));  // framed with the text it anchors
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

}  // namespace isoskin::ui
