#pragma once
// Private to the scene (ui/scene/src): VTK poly data and actors made from plain arrays, in the
// styles the scene draws them with. Positions are taken as given (model units), optionally
// through a transform.

#include <utility>
#include <vector>

#include <vtkSmartPointer.h>
#include <glm/glm.hpp>

class vtkActor;
class vtkPoints;
class vtkPolyData;
class vtkProperty;
class vtkUnsignedCharArray;

namespace isoskin::ui {

/// m * (p, 1), as a point.
glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p);

void setColour(vtkProperty* p, const glm::vec3& c);

/// Float points m * positions[i].
vtkSmartPointer<vtkPoints> makePoints(const std::vector<glm::vec3>& positions,
                                      const glm::mat4& m = glm::mat4(1.0f));

/// Triangles over `points`; InputError ("scene", naming `what`) for an index past them.
vtkSmartPointer<vtkPolyData> trianglePoly(vtkPoints* points, const std::vector<glm::uvec3>& tris,
                                          const char* what);

/// One vertex cell per point.
vtkSmartPointer<vtkPolyData> vertexPoly(vtkPoints* points);

/// A line cell per segment (two points each).
vtkSmartPointer<vtkPolyData> segmentsPoly(const std::vector<std::pair<glm::vec3, glm::vec3>>& segs);

/// An RGB array named "colours" of n tuples, set with setTuple (components clamped to [0, 1]).
vtkSmartPointer<vtkUnsignedCharArray> colourArray(size_t n);
void setTuple(vtkUnsignedCharArray* a, size_t i, const glm::vec3& c);

/// A smooth-shaded surface: point normals without splitting, so point data stays aligned.
vtkSmartPointer<vtkActor> surfaceActor(vtkPolyData* poly);
/// Points drawn as spheres of `pixels`, coloured by their point scalars when `scalars`.
vtkSmartPointer<vtkActor> pointsActor(vtkPolyData* poly, float pixels, bool scalars);
/// Lines drawn as tubes.
vtkSmartPointer<vtkActor> tubeActor(vtkPolyData* lines, float radius, int sides, bool capping);

}  // namespace isoskin::ui
