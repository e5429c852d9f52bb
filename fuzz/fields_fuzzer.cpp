// libFuzzer harness: the .vdb fields loader (loadFields), as `--fields FILE` reads it.

#include <cstdint>

#include "fuzz_input_file.h"
#include "isoskin/base/error.h"
#include "isoskin/fields/field_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = isoskin::fuzz::writeInput(data, size, ".vdb");
  try {
    isoskin::loadFields(path);
  } catch (const isoskin::InputError&) {
    // Refused with the problem named.
  }
  return 0;
}
