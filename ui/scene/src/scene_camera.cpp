// Scene: the camera framing of the model and picking on the corrected mesh.
#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkRenderWindow.h>

#include "scene_impl.h"

namespace isoskin::ui {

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
  const double t = std::tan(0.5 * glm::radians(kViewAngle));
  const double margin = 1.12;
  const double dist = wd + margin * std::max(wu / t, wr / (t * aspect)) + 1e-6 * impl_->diag;
  cam->SetViewAngle(kViewAngle);
  cam->SetFocalPoint(c.x, c.y, c.z);
  cam->SetPosition(c.x - dist * d.x, c.y - dist * d.y, c.z - dist * d.z);
  cam->SetViewUp(u.x, u.y, u.z);
  impl_->matchProjection();  // first: a switch to parallel sets a scale of its own
  cam->SetParallelScale(margin * std::max<double>(wu, wr / aspect));
  impl_->updateClipping();
}

void Scene::Impl::matchProjection() {
  // Side by side, a perspective camera sees each mesh from another side (the outer ones turned
  // by up to a dozen degrees), so two methods' identical poses look different; parallel rays
  // show every mesh from the same direction.
  vtkCamera* cam = renderer->GetActiveCamera();
  const bool parallel = in.meshes.size() > 1;
  if ((cam->GetParallelProjection() != 0) == parallel) return;
  // The same height at the focal point in either projection, so the switch keeps the view.
  const double t = std::tan(0.5 * glm::radians(cam->GetViewAngle()));
  if (parallel) cam->SetParallelScale(cam->GetDistance() * t);
  cam->SetParallelProjection(parallel);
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
  const std::vector<glm::vec3>& pos = m.correctedPositions();
  const glm::uvec3 tri = m.in.triangles.at(static_cast<size_t>(picker->GetCellId()));
  int best = -1;
  float bestDist = std::numeric_limits<float>::max();
  for (int k = 0; k < 3; ++k) {
    const uint32_t v = tri[k];
    if (v >= pos.size()) continue;
    const float dv = glm::distance(pos[v] + m.primaryOffset, hit);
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
      static_cast<size_t>(vertex) >= m.correctedPositions().size())
    return false;
  const glm::vec3 p = m.correctedPositions()[static_cast<size_t>(vertex)] + m.primaryOffset;
  m.renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
  m.renderer->WorldToDisplay();
  double out[3];
  m.renderer->GetDisplayPoint(out);
  x = out[0];
  y = out[1];
  return true;
}

}  // namespace isoskin::ui
