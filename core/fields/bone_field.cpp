#include "isoskin/fields/bone_field.h"

#include <mutex>

#include <openvdb/tools/Interpolation.h>

#include "bone_field_grids.h"

namespace isoskin {

void initialiseOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

glm::dvec3 indexOrigin(const BoneFieldInfo& info) {
  return glm::floor(info.boxMin / info.voxelSize) * info.voxelSize;
}

openvdb::math::Transform::Ptr fieldTransform(const BoneFieldInfo& info) {
  const double h = info.voxelSize;
  const glm::dmat4 m =
      info.restFrame * glm::dmat4(glm::dvec4(h, 0, 0, 0), glm::dvec4(0, h, 0, 0),
                                  glm::dvec4(0, 0, h, 0), glm::dvec4(indexOrigin(info), 1));
  // glm is column-major with column vectors; OpenVDB's Mat4d is row-major with row vectors
  // (v * M), so glm's memory read as rows is the matrix OpenVDB expects.
  openvdb::math::Mat4d vdb;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      vdb(c, r) = m[c][r];
  return openvdb::math::Transform::createLinearTransform(vdb);
}

BoneField::BoneField(BoneFieldInfo info, std::shared_ptr<const Grids> grids)
    : info_(std::move(info)),
      grids_(std::move(grids)),
      modelToLocal_(glm::inverse(info_.restFrame)) {}

bool BoneField::inSupport(const glm::dvec3& p) const {
  const glm::dvec3 local(modelToLocal_ * glm::dvec4(p, 1.0));
  return glm::all(glm::greaterThanEqual(local, info_.boxMin)) &&
         glm::all(glm::lessThanEqual(local, info_.boxMax));
}

namespace {

/// The grid's 8^3 blocks over the support box, for lookups without the tree: per block its
/// leaf's values (nullptr for a tile or the background) or the one value of the block.
template <class T>
struct BlockTable {
  static constexpr int kLog2 = 3;  // 8^3 leaves
  openvdb::Coord lo;               // first block, in block units
  int nx = 0, ny = 0, nz = 0;
  std::vector<const T*> leaves;
  std::vector<T> tiles;

  template <class Grid>
  BlockTable(const Grid& grid, const glm::dvec3& boxMin, const glm::dvec3& boxMax) {
    const glm::ivec3 a = glm::ivec3(glm::floor(boxMin)) >> kLog2;
    const glm::ivec3 b = (glm::ivec3(glm::floor(boxMax)) + 1) >> kLog2;  // the stencil's far side
    lo = openvdb::Coord(a.x, a.y, a.z);
    nx = b.x - a.x + 1;
    ny = b.y - a.y + 1;
    nz = b.z - a.z + 1;
    const size_t n = static_cast<size_t>(nx) * static_cast<size_t>(ny) * static_cast<size_t>(nz);
    leaves.assign(n, nullptr);
    tiles.assign(n, openvdb::zeroVal<T>());
    auto acc = grid.getConstAccessor();
    size_t i = 0;
    for (int x = 0; x < nx; ++x)
      for (int y = 0; y < ny; ++y)
        for (int z = 0; z < nz; ++z, ++i) {
          const openvdb::Coord c((lo.x() + x) << kLog2, (lo.y() + y) << kLog2,
                                 (lo.z() + z) << kLog2);
          if (const auto* leaf = acc.probeConstLeaf(c))
            leaves[i] = leaf->buffer().data();  // loads a delayed-loading leaf now
          else
            tiles[i] = acc.getValue(c);
        }
  }

  /// The block of voxel `c`, or -1 outside the table.
  long block(int x, int y, int z) const {
    const int bx = (x >> kLog2) - lo.x(), by = (y >> kLog2) - lo.y(), bz = (z >> kLog2) - lo.z();
    if (bx < 0 || by < 0 || bz < 0 || bx >= nx || by >= ny || bz >= nz) return -1;
    return (static_cast<long>(bx) * ny + by) * nz + bz;
  }
};

}  // namespace

struct FieldSampler::Impl {
  explicit Impl(const BoneField& field)
      : value(field.grids()->value->getConstAccessor()),
        gradient(field.grids()->gradient->getConstAccessor()),
        modelToIndex(glm::inverse(field.info().restFrame)),
        boxMin((field.info().boxMin - indexOrigin(field.info())) / field.info().voxelSize),
        boxMax((field.info().boxMax - indexOrigin(field.info())) / field.info().voxelSize),
        valueBlocks(*field.grids()->value, boxMin, boxMax),
        gradientBlocks(*field.grids()->gradient, boxMin, boxMax) {
    const double s = 1.0 / field.info().voxelSize;
    const glm::dvec3 o = -indexOrigin(field.info()) * s;
    modelToIndex = glm::dmat4(glm::dvec4(s, 0, 0, 0), glm::dvec4(0, s, 0, 0),
                              glm::dvec4(0, 0, s, 0), glm::dvec4(o, 1)) *
                   modelToIndex;
  }
  openvdb::FloatGrid::ConstAccessor value;
  openvdb::Vec3SGrid::ConstAccessor gradient;
  glm::dmat4 modelToIndex;
  glm::dvec3 boxMin, boxMax;  // index space
  BlockTable<float> valueBlocks;
  BlockTable<openvdb::Vec3s> gradientBlocks;
};

FieldSampler::FieldSampler(const BoneField& field) : impl_(std::make_unique<Impl>(field)) {}
FieldSampler::~FieldSampler() = default;
FieldSampler::FieldSampler(FieldSampler&&) noexcept = default;
FieldSampler& FieldSampler::operator=(FieldSampler&&) noexcept = default;

const glm::dmat4& FieldSampler::modelToIndex() const {
  return impl_->modelToIndex;
}
const glm::dvec3& FieldSampler::indexBoxMin() const {
  return impl_->boxMin;
}
const glm::dvec3& FieldSampler::indexBoxMax() const {
  return impl_->boxMax;
}

FieldSample FieldSampler::sample(const glm::dvec3& p) {
  return sampleIndex(glm::dvec3(impl_->modelToIndex * glm::dvec4(p, 1.0)));
}

namespace {

// OpenVDB's BoxSampler::trilinearInterpolation, term for term (so both paths give the same
// bits): data[i][j][k] is the value at (x + i, y + j, z + k).
template <class T>
T trilinear(const T (&data)[2][2][2], const openvdb::Vec3d& uvw) {
  auto lerp = [](const T& a, const T& b, double x) { return T(a + x * (b - a)); };
  const T a0 = lerp(data[0][0][0], data[0][0][1], uvw[2]);
  const T b0 = lerp(data[0][1][0], data[0][1][1], uvw[2]);
  const T r0 = lerp(a0, b0, uvw[1]);
  const T a1 = lerp(data[1][0][0], data[1][0][1], uvw[2]);
  const T b1 = lerp(data[1][1][0], data[1][1][1], uvw[2]);
  const T r1 = lerp(a1, b1, uvw[1]);
  return lerp(r0, r1, uvw[0]);
}

// The 2x2x2 stencil at `c`, from the block table: straight from one leaf's buffer (or one
// tile value) when the stencil lies inside one 8^3 block (most lookups: 7 in 8 along each
// axis), else voxel by voxel; the tree's accessor only outside the table (never inside the
// support box).
template <class T, class Accessor>
T sampleBox(const BlockTable<T>& table, Accessor& acc, const openvdb::Coord& c,
            const openvdb::Vec3d& uvw) {
  constexpr int kMask = 7;
  T data[2][2][2];
  auto offset = [](int x, int y, int z) {
    return ((x & kMask) << 6) | ((y & kMask) << 3) | (z & kMask);
  };
  if ((c.x() & kMask) != kMask && (c.y() & kMask) != kMask && (c.z() & kMask) != kMask) {
    const long b = table.block(c.x(), c.y(), c.z());
    if (b >= 0) {
      if (const T* leaf = table.leaves[static_cast<size_t>(b)]) {
        const T* v = leaf + offset(c.x(), c.y(), c.z());
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k)
              data[i][j][k] = v[64 * i + 8 * j + k];
      } else {
        const T t = table.tiles[static_cast<size_t>(b)];
        for (auto& plane : data)
          for (auto& row : plane)
            for (T& x : row)
              x = t;
      }
      return trilinear(data, uvw);
    }
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const int x = c.x() + i, y = c.y() + j, z = c.z() + k;
        const long b = table.block(x, y, z);
        if (b < 0) {
          data[i][j][k] = acc.getValue(openvdb::Coord(x, y, z));
        } else if (const T* leaf = table.leaves[static_cast<size_t>(b)]) {
          data[i][j][k] = leaf[offset(x, y, z)];
        } else {
          data[i][j][k] = table.tiles[static_cast<size_t>(b)];
        }
      }
  return trilinear(data, uvw);
}

}  // namespace

bool FieldSampler::inIndexBox(const glm::dvec3& ijk) const {
  return glm::all(glm::greaterThanEqual(ijk, impl_->boxMin)) &&
         glm::all(glm::lessThanEqual(ijk, impl_->boxMax));
}

namespace {

struct Cell {
  openvdb::Coord c;
  openvdb::Vec3d uvw;
};

Cell cellOf(const glm::dvec3& ijk) {
  const glm::dvec3 lo = glm::floor(ijk);
  return {openvdb::Coord(int(lo.x), int(lo.y), int(lo.z)),
          openvdb::Vec3d(ijk.x - lo.x, ijk.y - lo.y, ijk.z - lo.z)};
}

}  // namespace

double FieldSampler::sampleValueIndex(const glm::dvec3& ijk) {
  if (!inIndexBox(ijk)) return 0.0;
  const Cell cell = cellOf(ijk);
  return sampleBox(impl_->valueBlocks, impl_->value, cell.c, cell.uvw);
}

glm::dvec3 FieldSampler::sampleGradientIndex(const glm::dvec3& ijk) {
  if (!inIndexBox(ijk)) return glm::dvec3(0.0);
  const Cell cell = cellOf(ijk);
  const openvdb::Vec3s g = sampleBox(impl_->gradientBlocks, impl_->gradient, cell.c, cell.uvw);
  return glm::dvec3(g.x(), g.y(), g.z());
}

FieldSample FieldSampler::sampleIndex(const glm::dvec3& ijk) {
  FieldSample s;
  s.value = sampleValueIndex(ijk);
  s.gradient = sampleGradientIndex(ijk);
  return s;
}

const BoneField* BakedFields::findJoint(int joint) const {
  for (const BoneField& b : bones)
    if (b.info().joint == joint) return &b;
  return nullptr;
}

const BoneField* BakedFields::findBone(const std::string& name) const {
  for (const BoneField& b : bones)
    if (b.info().bone == name) return &b;
  return nullptr;
}

}  // namespace isoskin
