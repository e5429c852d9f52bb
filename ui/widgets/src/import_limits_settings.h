#pragma once
// The import limits kept between sessions (QSettings "import/memoryMiB", "import/seconds"), set
// by File > Import limits (import_limits_dialog.h), and the bounds that dialog and isoskin's
// --import-memory and --import-seconds accept: isoskin-cli's.

#include "isoskin/rig/import_sandbox.h"

namespace isoskin::ui {

constexpr int kMinImportMiB = 16;
constexpr int kMaxImportMiB = 1048576;
constexpr double kMinImportSeconds = 1.0;
constexpr double kMaxImportSeconds = 86400.0;

/// ImportLimits' defaults with the stored values in their place. A stored value that is not a
/// number within the bounds (settings edited by hand, another version) is ignored with a
/// warning on stderr: the default is used.
ImportLimits storedImportLimits();
/// Keeps `limits` for the next start: the memory in whole MiB, the CPU seconds (the wall clock
/// is 1.5 times that, ImportLimits::setSeconds).
void storeImportLimits(const ImportLimits& limits);

/// `limits.memoryBytes` in whole MiB, within the bounds.
int importMiB(const ImportLimits& limits);

}  // namespace isoskin::ui
