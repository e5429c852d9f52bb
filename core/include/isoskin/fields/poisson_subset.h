#pragma once
// Poisson-disk subset of a point set: well-spread HRBF centres (Vaillant et al. 2013, Sec. 4.1,
// which samples each bone's piece with a Poisson disk; DESIGN.md "Samples").

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// Indices (increasing) of a subset of `points` in which no two are closer than a radius chosen
/// by bisection so the subset holds at least `target` points and as few more as the bisection
/// finds: dart throwing over the points in a fixed pseudo-random order (mt19937 seeded with
/// `seed`, so the result is the same on every platform). Every distinct point when there are no
/// more than `target`; coincident points (within 1e-9 of the set's extent) count once. Any frame
/// and unit.
std::vector<size_t> poissonDiskSubset(const std::vector<glm::dvec3>& points, size_t target,
                                      uint32_t seed = 1);

}  // namespace isoskin
