#include "isoskin/fields/rest_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

std::vector<RestFit> measureRestFit(const Rig& rig, const std::vector<BoneSamples>& samples,
                                    const BakedFields& fields) {
  const std::vector<glm::vec3> welded = restMeshOf(rig)->positions;
  std::vector<RestFit> out;
  for (const BoneSamples& s : samples) {
    const BoneField* field = fields.findJoint(s.bone.joint);
    if (field == nullptr || field->empty()) continue;
    FieldSampler sampler(*field);
    std::vector<uint32_t> culled = s.culled;
    std::sort(culled.begin(), culled.end());
    RestFit fit;
    fit.joint = s.bone.joint;
    for (uint32_t id : s.vertices) {
      const FieldSample f = sampler.sample(glm::dvec3(welded[id]));
      const double g = glm::length(f.gradient);
      fit.distance.push_back(g > 0.0 ? std::abs(f.value - 0.5) / g / field->info().radius
                                     : std::numeric_limits<double>::infinity());
      fit.culled.push_back(std::binary_search(culled.begin(), culled.end(), id));
    }
    out.push_back(std::move(fit));
  }
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const size_t k = std::min(values.size() - 1,
                            static_cast<size_t>(std::ceil(q * double(values.size()))) - (q > 0));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace isoskin
