#include "isoskin/skinning/deformer.h"

#include "isoskin/base/error.h"
#include "isoskin/skinning/delta_mush.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
namespace {

using SkinFunction = void (*)(const Rig&, const std::vector<glm::mat4>&, std::vector<glm::vec3>&);

class BaseDeformer : public Deformer {
 public:
  BaseDeformer(const Rig& rig, std::string name, SkinFunction skin)
      : rig_(rig), name_(std::move(name)), skin_(skin) {}
  std::string name() const override { return name_; }
  void deform(const Pose& pose, std::vector<glm::vec3>& out) override {
    skin_(rig_, skinningMatrices(rig_, pose), out);
  }

 private:
  const Rig& rig_;
  std::string name_;
  SkinFunction skin_;
};

}  // namespace

std::unique_ptr<Deformer> makeBaseDeformer(const Rig& rig, const std::string& method) {
  if (method == "lbs") return std::make_unique<BaseDeformer>(rig, method, &skinLbs);
  if (method == "dqs") return std::make_unique<BaseDeformer>(rig, method, &skinDqs);
  if (method == "deltamush") return std::make_unique<DeltaMushDeformer>(rig);
  throw InputError("--method",
                   "unknown skinning method '" + method + "' (expected lbs, dqs or deltamush)");
}

}  // namespace isoskin
