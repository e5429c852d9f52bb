#pragma once
// OpenVDB side of BoneField: included only by the files that build, sample, save or mesh the
// grids (OpenVDB's headers are slow to compile).

#include <openvdb/openvdb.h>

#include "isoskin/fields/bone_field.h"

namespace isoskin {

struct BoneField::Grids {
  openvdb::FloatGrid::Ptr value;     // f = t_r(d); background 0 (outside)
  openvdb::Vec3SGrid::Ptr gradient;  // grad f, model rest frame; background 0
};

/// openvdb::initialize(), once per process (registers the grid types for file I/O).
void initialiseOpenVdb();

/// Bone-local position of voxel (0, 0, 0): the lattice point floor(boxMin / voxelSize) *
/// voxelSize. The grids index from there, so the whole box sits in one top-level node of the
/// tree; a box straddling the bone's axis would otherwise take up to eight of them (~6 MB).
glm::dvec3 indexOrigin(const BoneFieldInfo& info);

/// The grids' index-to-world map: world (model rest frame) =
/// restFrame * (indexOrigin + voxelSize * ijk).
openvdb::math::Transform::Ptr fieldTransform(const BoneFieldInfo& info);

}  // namespace isoskin
