#include "isoskin/io/cache_axes.h"

#include "isoskin/base/error.h"

namespace isoskin {

CacheAxes parseCacheAxes(const std::string& text, const std::string& option) {
  if (text == "model") return CacheAxes::Model;
  if (text == "blender") return CacheAxes::Blender;
  throw InputError(option, "'" + text + "' is not one of: model, blender");
}

glm::vec3 toCacheAxes(CacheAxes axes, const glm::vec3& p) {
  return axes == CacheAxes::Blender ? glm::vec3(p.x, -p.z, p.y) : p;
}

}  // namespace isoskin
