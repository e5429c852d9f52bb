#pragma once
// A look at a glTF 2.0 file's JSON before Assimp reads it, for what Assimp 5.2 (Debian 12's)
// gets wrong or does not check:
// - it crashes on a skin without inverseBindMatrices and reads normalised-integer weights as
//   garbage (it also drops the STEP/CUBICSPLINE interpolation mode: gltf_samplers.h reads the
//   samplers from the file instead);
// - it trusts the sizes in the file: an accessor or buffer view larger than the data behind
//   it is read out of bounds or allocated as declared, so every one is checked here first;
// - it follows buffer URIs anywhere, so only files inside the model's folder are allowed.
// Images are never decoded here, and Assimp keeps their bytes without decoding them either.

#include <cstdint>
#include <string>
#include <vector>

namespace isoskin {

/// The most bytes one embedded (data: URI) buffer or image may hold after decoding, and the
/// most one accessor without a buffer view (all zeros) may make Assimp allocate.
constexpr uint64_t kGltfMaxEmbeddedBytes = 512ull << 20;

/// Throws InputError naming the file for:
/// - a malformed .gltf/.glb container or JSON;
/// - a buffer whose URI leaves the model's folder (`..`, an absolute path, `file:`, a network
///   scheme; the URI is named), whose file is missing, or whose data is shorter than its
///   byteLength; a data: URI that is not base64 or decodes to more than `maxEmbeddedBytes`;
/// - a buffer view outside its buffer, an accessor outside its buffer view (with its stride,
///   and its sparse indices and values), or an accessor of an unknown type or component type;
/// - a skin without inverseBindMatrices, and WEIGHTS_n stored as integers.
/// `warnings` is for what it finds usable but doubtful (nothing at present). Nothing the file
/// declares is allocated before it is checked.
void preflightGltf(const std::string& path, std::vector<std::string>& warnings,
                   uint64_t maxEmbeddedBytes = kGltfMaxEmbeddedBytes);

}  // namespace isoskin
