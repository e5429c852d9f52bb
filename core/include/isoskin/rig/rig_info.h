#pragma once
// A summary of a rig for `isoskin-cli info`: counts, hierarchy, clips, influence statistics
// and the importer's warnings, as text or JSON.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "isoskin/rig/rig.h"
#include "isoskin/rig/rig_import.h"

namespace isoskin {

nlohmann::json rigInfoJson(const Rig& rig, const ImportReport& report);
std::string rigInfoText(const Rig& rig, const ImportReport& report);

}  // namespace isoskin
