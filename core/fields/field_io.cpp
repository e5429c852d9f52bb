#include "isoskin/fields/field_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include <openvdb/io/File.h>
#include <openvdb/io/Stream.h>

#include "bone_field_grids.h"
#include "isoskin/base/error.h"
#include "isoskin/io/atomic_file.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;

openvdb::Vec3d toVdb(const glm::dvec3& v) {
  return openvdb::Vec3d(v.x, v.y, v.z);
}
glm::dvec3 toGlm(const openvdb::Vec3d& v) {
  return glm::dvec3(v.x(), v.y(), v.z());
}

openvdb::Mat4d toVdb(const glm::dmat4& m) {
  openvdb::Mat4d out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out(r, c) = m[c][r];  // stored as written: rows are rows
  return out;
}

glm::dmat4 toGlm(const openvdb::Mat4d& m) {
  glm::dmat4 out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out[c][r] = m(r, c);
  return out;
}

void writeInfo(const BoneFieldInfo& info, const char* field, openvdb::GridBase& grid) {
  grid.setName(info.bone + "." + field);
  grid.insertMeta("isoskin_bone", openvdb::StringMetadata(info.bone));
  grid.insertMeta("isoskin_field", openvdb::StringMetadata(field));
  grid.insertMeta("isoskin_joint", openvdb::Int32Metadata(info.joint));
  grid.insertMeta("isoskin_radius", openvdb::DoubleMetadata(info.radius));
  grid.insertMeta("isoskin_voxel_size", openvdb::DoubleMetadata(info.voxelSize));
  grid.insertMeta("isoskin_rest_transform", openvdb::Mat4DMetadata(toVdb(info.restFrame)));
  grid.insertMeta("isoskin_bone_start", openvdb::Vec3DMetadata(toVdb(info.start)));
  grid.insertMeta("isoskin_bone_end", openvdb::Vec3DMetadata(toVdb(info.end)));
  grid.insertMeta("isoskin_box_min", openvdb::Vec3DMetadata(toVdb(info.boxMin)));
  grid.insertMeta("isoskin_box_max", openvdb::Vec3DMetadata(toVdb(info.boxMax)));
  grid.insertMeta("isoskin_bound_capsule", openvdb::Vec3DMetadata(openvdb::Vec3d(
                                               info.bound.z0, info.bound.z1, info.bound.radius)));
  grid.insertMeta("isoskin_bound_box_min", openvdb::Vec3DMetadata(toVdb(info.bound.boxMin)));
  grid.insertMeta("isoskin_bound_box_max", openvdb::Vec3DMetadata(toVdb(info.bound.boxMax)));
  grid.insertMeta("isoskin_samples", openvdb::Int64Metadata(int64_t(info.samples)));
  grid.insertMeta("isoskin_end_caps", openvdb::Int64Metadata(int64_t(info.endCaps)));
  grid.insertMeta("isoskin_fit_max_value", openvdb::DoubleMetadata(info.fit.maxValueResidual));
  grid.insertMeta("isoskin_fit_max_angle_deg", openvdb::DoubleMetadata(info.fit.maxAngleDegrees));
  grid.insertMeta("isoskin_fit_regularised", openvdb::BoolMetadata(info.fit.regularised));
  grid.insertMeta("isoskin_fit_seconds", openvdb::DoubleMetadata(info.fitSeconds));
  grid.insertMeta("isoskin_bake_seconds", openvdb::DoubleMetadata(info.bakeSeconds));
}

// Reads metadata `key` of type T, or throws naming the file and grid.
template <class T>
T meta(const openvdb::GridBase& grid, const char* key, const std::string& path) {
  const auto m = grid.getMetadata<openvdb::TypedMetadata<T>>(key);
  if (!m)
    throw InputError(path, "grid '" + grid.getName() + "' lacks isoskin metadata '" + key + "'");
  return m->value();
}

BoneFieldInfo readInfo(const openvdb::GridBase& grid, const std::string& path) {
  BoneFieldInfo info;
  info.bone = meta<std::string>(grid, "isoskin_bone", path);
  info.joint = meta<int32_t>(grid, "isoskin_joint", path);
  info.radius = meta<double>(grid, "isoskin_radius", path);
  info.voxelSize = meta<double>(grid, "isoskin_voxel_size", path);
  info.restFrame = toGlm(meta<openvdb::Mat4d>(grid, "isoskin_rest_transform", path));
  info.start = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_bone_start", path));
  info.end = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_bone_end", path));
  info.boxMin = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_box_min", path));
  info.boxMax = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_box_max", path));
  const glm::dvec3 capsule = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_bound_capsule", path));
  info.bound.z0 = capsule.x;
  info.bound.z1 = capsule.y;
  info.bound.radius = capsule.z;
  info.bound.boxMin = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_bound_box_min", path));
  info.bound.boxMax = toGlm(meta<openvdb::Vec3d>(grid, "isoskin_bound_box_max", path));
  info.samples = size_t(meta<int64_t>(grid, "isoskin_samples", path));
  info.endCaps = size_t(meta<int64_t>(grid, "isoskin_end_caps", path));
  info.fit.maxValueResidual = meta<double>(grid, "isoskin_fit_max_value", path);
  info.fit.maxAngleDegrees = meta<double>(grid, "isoskin_fit_max_angle_deg", path);
  info.fit.regularised = meta<bool>(grid, "isoskin_fit_regularised", path);
  info.fitSeconds = meta<double>(grid, "isoskin_fit_seconds", path);
  info.bakeSeconds = meta<double>(grid, "isoskin_bake_seconds", path);
  bool finite = std::isfinite(info.radius) && info.radius > 0.0 && std::isfinite(info.voxelSize) &&
                info.voxelSize > 0.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      finite = finite && std::isfinite(info.restFrame[c][r]);
  for (const glm::dvec3& v : {info.start, info.end, info.boxMin, info.boxMax, capsule,
                              info.bound.boxMin, info.bound.boxMax})
    finite = finite && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  if (!finite)
    throw InputError(path, "grid '" + grid.getName() +
                               "' has a non-finite or non-positive "
                               "radius, voxel size, frame or box");
  return info;
}

template <class GridT, class Check>
void checkValues(const GridT& grid, const std::string& path, Check&& ok) {
  for (auto it = grid.cbeginValueOn(); it; ++it)
    if (!ok(*it))
      throw InputError(path, "grid '" + grid.getName() +
                                 "' holds a value that is not finite or "
                                 "out of range");
}

// The grids and file metadata saveFields writes. Shallow copies share the voxels but carry their
// own name and metadata.
std::pair<openvdb::GridPtrVec, openvdb::MetaMap> gridsOf(const BakedFields& fields) {
  initialiseOpenVdb();
  openvdb::GridPtrVec grids;
  for (const BoneField& bone : fields.bones) {
    if (bone.empty()) continue;
    openvdb::GridBase::Ptr value = bone.grids()->value->copyGrid();
    openvdb::GridBase::Ptr gradient = bone.grids()->gradient->copyGrid();
    writeInfo(bone.info(), "f", *value);
    writeInfo(bone.info(), "grad", *gradient);
    grids.push_back(value);
    grids.push_back(gradient);
  }
  openvdb::MetaMap fileMeta;
  fileMeta.insertMeta("isoskin_version", openvdb::StringMetadata("isoskin 0.1.0"));
  fileMeta.insertMeta("isoskin_model", openvdb::StringMetadata(fields.model));
  fileMeta.insertMeta("isoskin_params", openvdb::StringMetadata(paramsToJson(fields.params, -1)));
  return {std::move(grids), std::move(fileMeta)};
}

// Reads the fields from an OpenVDB stream; `path` names it in the errors.
BakedFields readFields(std::istream& in, const std::string& path) {
  initialiseOpenVdb();
  openvdb::GridPtrVecPtr grids;
  openvdb::MetaMap::Ptr fileMeta;
  try {
    // A stream that throws on a short read: OpenVDB does not check every read, and at the end
    // of a truncated file it took an unread (arbitrary) string length, allocating and quoting
    // up to 4 GB.
    in.exceptions(std::ios::failbit | std::ios::badbit);
    openvdb::io::Stream stream(in, /*delayLoad=*/false);
    grids = stream.getGrids();
    fileMeta = stream.getMetadata();
  } catch (const std::ios_base::failure&) {
    throw InputError(path, "not a readable OpenVDB file (truncated)");
  } catch (const openvdb::Exception& e) {
    throw InputError(path, "not a readable OpenVDB file (truncated?): " + libraryMessage(e.what()));
  } catch (const std::bad_alloc&) {  // OpenVDB allocates the sizes the file declares
    throw InputError(path, "not a readable OpenVDB file (it declares impossible sizes)");
  }
  const auto params = fileMeta->getMetadata<openvdb::StringMetadata>("isoskin_params");
  if (!params) throw InputError(path, "not an isoskin fields file (no isoskin_params metadata)");
  BakedFields out;
  out.params = paramsFromJson(params->value(), path + " (isoskin_params)");
  if (const auto model = fileMeta->getMetadata<openvdb::StringMetadata>("isoskin_model"))
    out.model = model->value();

  // Pair the grids by bone, in file order.
  std::vector<std::string> order;
  std::map<std::string, std::pair<openvdb::FloatGrid::Ptr, openvdb::Vec3SGrid::Ptr>> byBone;
  for (const openvdb::GridBase::Ptr& grid : *grids) {
    const std::string bone = meta<std::string>(*grid, "isoskin_bone", path);
    const std::string field = meta<std::string>(*grid, "isoskin_field", path);
    auto& pair = byBone[bone];
    if (pair.first == nullptr && pair.second == nullptr) order.push_back(bone);
    if (field == "f" && (pair.first = openvdb::gridPtrCast<openvdb::FloatGrid>(grid))) continue;
    if (field == "grad" && (pair.second = openvdb::gridPtrCast<openvdb::Vec3SGrid>(grid))) continue;
    throw InputError(path,
                     "grid '" + grid->getName() + "' is not a float 'f' or vec3s 'grad' grid");
  }
  for (const std::string& bone : order) {
    const auto& [value, gradient] = byBone[bone];
    if (!value || !gradient)
      throw InputError(path,
                       "bone '" + bone + "' lacks its " + (value ? "'grad'" : "'f'") + " grid");
    checkValues(*value, path, [](float v) { return v >= 0.0f && v <= 1.0f; });
    checkValues(*gradient, path, [](const openvdb::Vec3s& g) {
      return std::isfinite(g.x()) && std::isfinite(g.y()) && std::isfinite(g.z());
    });
    BoneFieldInfo info = readInfo(*value, path);
    info.activeVoxels = value->tree().activeLeafVoxelCount();
    info.activeTiles = value->tree().activeTileCount();
    info.memoryBytes = value->memUsage() + gradient->memUsage();
    auto g = std::make_shared<BoneField::Grids>();
    g->value = value;
    g->gradient = gradient;
    out.bones.emplace_back(std::move(info), std::move(g));
  }
  if (out.bones.empty()) throw InputError(path, "the file holds no bone fields");
  return out;
}

}  // namespace

void saveFields(const std::string& path, const BakedFields& fields) {
  const auto [grids, fileMeta] = gridsOf(fields);
  AtomicFile out(path);
  try {
    openvdb::io::File file(out.tempPath());
    file.write(grids, fileMeta);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw InputError(path, "cannot write the fields: " + libraryMessage(e.what()));
  }
  out.commit();
}

BakedFields loadFields(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "not a regular file");
  if (fs::file_size(path, ec) == 0) throw InputError(path, "the file is empty");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  return readFields(in, path);
}

std::string encodeFields(const BakedFields& fields) {
  const auto [grids, fileMeta] = gridsOf(fields);
  std::ostringstream out(std::ios::binary);
  openvdb::io::Stream(out).write(grids, fileMeta);
  return out.str();
}

BakedFields decodeFields(const std::string& bytes, const std::string& path) {
  std::istringstream in(bytes, std::ios::binary);
  return readFields(in, path);
}

void checkFieldsFor(const BakedFields& fields, const Rig& rig, const std::string& path) {
  for (const BoneField& f : fields.bones) {
    const int j = f.info().joint;
    if (j < 0 || static_cast<size_t>(j) >= rig.joints.size() ||
        rig.joints[static_cast<size_t>(j)].name != f.info().bone)
      throw InputError(path, "was baked for another model ('" + fields.model + "'): the rig '" +
                                 rig.name + "' has no joint " + std::to_string(j) + " named '" +
                                 f.info().bone + "'");
  }
}

BakedFields loadFieldsIsolated(const std::string& path, const ImportLimits& limits,
                               Progress& progress) {
  return decodeFields(
      runIsolated({"--fields", path}, path, "the fields reader (OpenVDB)", limits, progress), path);
}

std::string fieldsWorkerTask(const std::vector<std::string>& args) {
  return encodeFields(loadFields(args.at(0)));
}

}  // namespace isoskin
