#include "isoskin/fields/field_bake.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "bone_field_grids.h"
#include "isoskin/base/error.h"

namespace isoskin {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The voxels covering the support box, from (0, 0, 0) at indexOrigin(info).
openvdb::CoordBBox indexBox(const BoneFieldInfo& info) {
  const glm::dvec3 hi = glm::ceil((info.boxMax - indexOrigin(info)) / info.voxelSize);
  return openvdb::CoordBBox(openvdb::Coord(0, 0, 0),
                            openvdb::Coord(int(hi.x), int(hi.y), int(hi.z)));
}

// Shares one Progress between the threads that bake bones: counts work units and lets one
// thread at a time poll it, so the Progress needs no locking of its own.
class SharedProgress {
 public:
  SharedProgress(Progress& progress, size_t total) : progress_(progress), total_(total) {}
  bool advance(size_t units) {
    const size_t done = done_ += units;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (lock.owns_lock() && !stop_ &&
        progress_.wasInterrupted(static_cast<int>(100 * done / std::max<size_t>(total_, 1))))
      stop_ = true;
    return stop_;
  }
  bool stopped() const { return stop_; }
  /// After the workers: the 100% a worker may have skipped (another held the lock) is said once.
  void finish() {
    if (!stop_ && progress_.wasInterrupted(100)) stop_ = true;
  }

 private:
  Progress& progress_;
  size_t total_;
  std::atomic<size_t> done_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
};

}  // namespace

void layoutField(const std::vector<glm::dvec3>& points, const glm::dmat4& restFrame, double radius,
                 int resolution, BoneFieldInfo& info, double boundMargin) {
  const glm::dmat4 toLocal = glm::inverse(restFrame);
  std::vector<glm::dvec3> local;
  local.reserve(points.size());
  for (const glm::dvec3& p : points)
    local.emplace_back(toLocal * glm::dvec4(p, 1.0));
  info.restFrame = restFrame;
  info.radius = radius;
  info.bound = boundOfSamples(local, boundMargin * radius);
  const FieldBound& b = info.bound;
  // t_r(d) = 0 once the bounded distance reaches r: r past the box and past the capsule.
  const double reach = b.radius + radius;
  info.boxMin = glm::max(b.boxMin - glm::dvec3(radius), glm::dvec3(-reach, -reach, b.z0 - reach));
  info.boxMax = glm::min(b.boxMax + glm::dvec3(radius), glm::dvec3(reach, reach, b.z1 + reach));
  const glm::dvec3 size = info.boxMax - info.boxMin;
  info.voxelSize = std::max({size.x, size.y, size.z}) / std::max(resolution, 1);
}

BoneField bakeField(const Hrbf& hrbf, BoneFieldInfo info, const std::function<bool()>& slabDone) {
  initialiseOpenVdb();
  const auto t0 = std::chrono::steady_clock::now();
  const openvdb::CoordBBox box = indexBox(info);
  openvdb::tools::Dense<float> values(box, 0.0f);
  openvdb::tools::Dense<openvdb::Vec3s> gradients(box, openvdb::Vec3s(0.0f));
  std::atomic<bool> stop{false};
  const double h = info.voxelSize;
  const glm::dvec3 origin = indexOrigin(info);
  const glm::dmat3 rotation(info.restFrame);  // rigid: bone-local to model directions
  const double blend = 0.1 * info.radius;
  tbb::parallel_for(
      tbb::blocked_range<int>(box.min().x(), box.max().x() + 1),
      [&](const tbb::blocked_range<int>& xs) {
        for (int x = xs.begin(); x != xs.end() && !stop; ++x) {
          for (int y = box.min().y(); y <= box.max().y(); ++y)
            for (int z = box.min().z(); z <= box.max().z(); ++z) {
              const glm::dvec3 p(info.restFrame *
                                 glm::dvec4(origin + h * glm::dvec3(x, y, z), 1.0));
              glm::dvec3 gradD, gradLocal, gradB;
              const double d = hrbf.valueAndGradient(p, gradD);
              gradLocal = glm::transpose(rotation) * gradD;
              const double db = boundedDistance(info.bound, origin + h * glm::dvec3(x, y, z), d,
                                                gradLocal, blend, gradB);
              const FieldSample s = compactField(db, rotation * gradB, info.radius);
              const openvdb::Coord ijk(x, y, z);
              values.setValue(ijk, static_cast<float>(s.value));
              gradients.setValue(ijk, openvdb::Vec3s(float(s.gradient.x), float(s.gradient.y),
                                                     float(s.gradient.z)));
            }
          if (slabDone && slabDone()) stop = true;
        }
      });
  if (stop) return {};

  auto grids = std::make_shared<BoneField::Grids>();
  grids->value = openvdb::FloatGrid::create(0.0f);
  grids->gradient = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  // Voxels equal to the background (f = 0 and grad f = 0 outside; grad f = 0 deep inside) are
  // not stored; constant leaves (f = 1 deep inside) collapse into tiles.
  openvdb::tools::copyFromDense(values, *grids->value, 0.0f);
  openvdb::tools::copyFromDense(gradients, *grids->gradient, openvdb::Vec3s(0.0f));
  openvdb::tools::prune(grids->value->tree());
  openvdb::tools::prune(grids->gradient->tree());
  const openvdb::math::Transform::Ptr transform = fieldTransform(info);
  grids->value->setTransform(transform);
  grids->gradient->setTransform(transform->copy());
  grids->value->setGridClass(openvdb::GRID_FOG_VOLUME);
  grids->gradient->setVectorType(openvdb::VEC_COVARIANT);

  info.activeVoxels = grids->value->tree().activeLeafVoxelCount();
  info.activeTiles = grids->value->tree().activeTileCount();
  info.memoryBytes = grids->value->memUsage() + grids->gradient->memUsage();
  info.bakeSeconds = secondsSince(t0);
  return BoneField(std::move(info), std::move(grids));
}

BakedFields bakeFields(const Rig& rig, const std::vector<BoneSamples>& samples,
                       const ImplicitSkinningParams& params, Progress& progress) {
  validateParams(params, "parameters");
  BakedFields out;
  out.model = rig.name;
  out.params = params;
  const double diagonal = rig.boundingDiagonal();
  std::vector<BoneFieldInfo> infos(samples.size());
  size_t total = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const BoneSamples& s = samples[i];
    BoneFieldInfo& info = infos[i];
    info.bone = rig.joints[static_cast<size_t>(s.bone.joint)].name;
    info.joint = s.bone.joint;
    info.start = s.bone.start;
    info.end = s.bone.end;
    info.samples = s.points.size();
    info.endCaps = s.endCaps;
    // A bone whose samples all lie on its axis still needs a support.
    const double radius = std::max(params.field.radiusScale * s.farthest, 1e-4 * diagonal);
    layoutField(s.points, boneRestFrame(s.bone), radius, params.field.resolution, info,
                params.field.boundMargin);
    total += static_cast<size_t>(indexBox(info).dim().x()) + 1;  // the fit counts as a slab
  }

  progress.start("fit and bake");
  SharedProgress shared(progress, total);
  std::vector<BoneField> fields(samples.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 1),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t i = range.begin(); i != range.end(); ++i) {
                        if (shared.stopped()) return;
                        const auto t0 = std::chrono::steady_clock::now();
                        const Hrbf hrbf =
                            Hrbf::fit(samples[i].points, samples[i].normals, &infos[i].fit);
                        infos[i].fitSeconds = secondsSince(t0);
                        if (shared.advance(1)) return;
                        fields[i] = bakeField(hrbf, infos[i], [&] { return shared.advance(1); });
                      }
                    });
  shared.finish();
  progress.end();
  if (shared.stopped()) throw Cancelled();
  out.bones = std::move(fields);
  return out;
}

}  // namespace isoskin
