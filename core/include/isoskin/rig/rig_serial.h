#pragma once
// The compact binary form in which the import worker hands a rig and its import report back to
// the process that asked for it (import_sandbox.h). Arrays go as their raw bytes behind a
// count, in the machine's own byte order: writer and reader are the same build on the same
// machine, so nothing is converted and a 12,597-vertex rig encodes in well under a millisecond.

#include <string>

#include "isoskin/rig/rig.h"
#include "isoskin/rig/rig_import.h"

namespace isoskin {

/// The rig and the report as bytes: "ISKR", a format version, then every field of both.
std::string encodeImport(const Rig& rig, const ImportReport& report);

/// Reads what encodeImport wrote into `rig` and `report`. The bytes come from a process that
/// read an untrusted file, so every count is checked against the bytes left before anything is
/// allocated, every index against its array, and the rig goes through validateRig. Throws
/// InputError naming `source` when the bytes are cut off or inconsistent.
void decodeImport(const std::string& bytes, const std::string& source, Rig& rig,
                  ImportReport& report);

}  // namespace isoskin
