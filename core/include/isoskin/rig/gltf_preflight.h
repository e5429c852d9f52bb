#pragma once
// A look at a glTF 2.0 file's JSON before Assimp reads it, for what Assimp 5.2 (Debian 12's)
// gets wrong: it crashes on a skin without inverseBindMatrices, reads normalised-integer
// weights as garbage. (It also drops the STEP/CUBICSPLINE interpolation mode: gltf_samplers.h
// reads the samplers from the file instead.)

#include <string>
#include <vector>

namespace isoskin {

/// Throws InputError naming the file for a malformed .gltf/.glb container or JSON, a skin
/// without inverseBindMatrices, and WEIGHTS_n stored as integers. `warnings` is for what it
/// finds usable but doubtful (nothing at present).
void preflightGltf(const std::string& path, std::vector<std::string>& warnings);

}  // namespace isoskin
