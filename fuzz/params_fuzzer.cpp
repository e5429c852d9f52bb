// libFuzzer harness: the parameters JSON (paramsFromJson), then the accepted parameters
// written and read back, which must give the same JSON.

#include <cstdint>
#include <string>

#include "isoskin/base/error.h"
#include "isoskin/base/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const isoskin::ImplicitSkinningParams params = isoskin::paramsFromJson(text, "fuzz.json");
    const std::string json = isoskin::paramsToJson(params);
    if (isoskin::paramsToJson(isoskin::paramsFromJson(json, "again.json")) != json)
      __builtin_trap();
  } catch (const isoskin::InputError&) {
    // Refused with the key named.
  }
  return 0;
}
