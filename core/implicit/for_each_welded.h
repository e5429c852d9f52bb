#pragma once
// Parallel loops over welded vertices for the implicit deformer's passes (private to
// core/implicit/). Each pass reads one buffer and writes another, so the result does not depend
// on the number of threads or on scheduling.

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace isoskin {

inline constexpr size_t kWeldedGrain = 256;

template <class Body>
void forEachWelded(size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kWeldedGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t w = r.begin(); w != r.end(); ++w)
                        body(w);
                    });
}

/// The same with per-thread state: body(w, local), local = threads.local() fetched once per
/// block.
template <class Threads, class Body>
void forEachWelded(size_t n, Threads& threads, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kWeldedGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      auto& local = threads.local();
                      for (size_t w = r.begin(); w != r.end(); ++w)
                        body(w, local);
                    });
}

}  // namespace isoskin
