#pragma once
// Baked fields as one .vdb file (DESIGN.md "Baking"): per bone a FloatGrid "<bone>.f" (f, fog
// volume) and a Vec3SGrid "<bone>.grad" (grad f, model rest frame), both placed in the model's
// rest frame by their transforms, so Houdini, Blender and vdb_print read them as they are.
// Metadata: per grid isoskin_bone, isoskin_field ("f" or "grad"), isoskin_joint, isoskin_radius,
// isoskin_rest_transform (bone-local to model, column vectors: translation in the last
// column), isoskin_voxel_size, isoskin_bone_start/end, isoskin_box_min/max (bone-local),
// the fit's figures; per file isoskin_model, isoskin_params (JSON) and isoskin_version.

#include <string>
#include <vector>

#include "isoskin/base/progress.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// Writes to a temporary file beside `path` and renames it, so an interrupted save leaves no
/// half file. Throws InputError naming the file when it cannot be written.
void saveFields(const std::string& path, const BakedFields& fields);

/// Reads a file written by saveFields. Throws InputError naming the file and the problem when it
/// is missing, empty, not an OpenVDB file, truncated, lacks isoskin's metadata or a grid, or holds
/// non-finite data. The bones come back in the order they were saved.
BakedFields loadFields(const std::string& path);

/// Checks that the fields belong to `rig`: each bone's joint index exists and carries the same
/// name. Throws InputError naming `path` and the first bone that does not.
void checkFieldsFor(const BakedFields& fields, const Rig& rig, const std::string& path);

/// loadFields(path) in the import worker (import_sandbox.h: the task fieldsWorkerTask) under
/// `limits`: OpenVDB (10) trusts the sizes a file declares (an uncompressed block is read into
/// its leaf buffer before its length is checked, a heap overflow on a corrupt file), so only
/// the worker parses the file, and this process reads back the stream that OpenVDB wrote from
/// the checked grids. Throws InputError naming the file for what loadFields refuses and for an
/// abort, a crash or a limit reached in the worker; Cancelled when `progress` asks to stop.
BakedFields loadFieldsIsolated(const std::string& path, const ImportLimits& limits = {},
                               Progress& progress = noProgress());

/// The worker's task "--fields": encodeFields(loadFields(args[0])).
std::string fieldsWorkerTask(const std::vector<std::string>& args);

/// The bytes saveFields writes, in memory (how the import worker hands fields back).
std::string encodeFields(const BakedFields& fields);
/// Reads bytes from encodeFields (or a whole .vdb file) with loadFields' checks; `path` names
/// them in the errors.
BakedFields decodeFields(const std::string& bytes, const std::string& path);

}  // namespace isoskin
