// libFuzzer harness: the model importer (importRig, with the glTF preflight) on glTF, glb, FBX
// and COLLADA, the kind told by the content as Assimp itself would, then the rig through the
// import sandbox's compact form and back.

#include <cstdint>
#include <cstring>
#include <string>

#include "assimp_assert_hook.h"
#include "fuzz_input_file.h"
#include "isoskin/base/error.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/rig/rig_serial.h"

namespace {

bool startsWith(const uint8_t* data, size_t size, const char* prefix) {
  const size_t n = std::strlen(prefix);
  return size >= n && std::memcmp(data, prefix, n) == 0;
}

bool contains(const uint8_t* data, size_t size, const char* needle) {
  const std::string text(reinterpret_cast<const char*>(data), size < 4096 ? size : 4096);
  return text.find(needle) != std::string::npos;
}

/// The extension the file would have: .glb (binary glTF), .fbx (binary or ASCII FBX), .dae
/// (COLLADA XML), else .gltf (JSON).
const char* extensionFor(const uint8_t* data, size_t size) {
  if (startsWith(data, size, "glTF")) return ".glb";
  if (startsWith(data, size, "Kaydara FBX Binary") || contains(data, size, "FBXHeaderExtension"))
    return ".fbx";
  if (contains(data, size, "<COLLADA")) return ".dae";
  return ".gltf";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = isoskin::fuzz::writeInput(data, size, extensionFor(data, size));
  try {
    isoskin::ImportReport report;
    const isoskin::Rig rig = isoskin::importRig(path, report);
    isoskin::Rig back;
    isoskin::ImportReport backReport;
    isoskin::decodeImport(isoskin::encodeImport(rig, report), path, back, backReport);
    if (back.vertexCount() != rig.vertexCount() || back.joints.size() != rig.joints.size())
      __builtin_trap();
  } catch (const isoskin::InputError&) {
    // Refused with a message: the expected way out for a broken file.
  } catch (const isoskin::fuzz::AssimpAssertion&) {
    // Assimp's own invariant, reported by the import worker in the programs.
  }
  return 0;
}
