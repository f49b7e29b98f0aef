// Parallel loops over index ranges (TBB's parallel_for underneath), for the .cpp files that run
// bodies in parallel. In a ThreadSanitizer build (scripts/sanitize.sh thread) they also show it the
// fork and the join that TBB's scheduler provides: Debian's libtbb is not instrumented, so without
// them every read a body makes of what the caller wrote before the loop, and every read the caller
// makes of what the bodies wrote, would be reported as a race. No edge is made between two bodies,
// so races between them are still found.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace aff {

/// ThreadSanitizer's happens-before edges by address: what a thread did before tsanRelease(a) is
/// seen by a thread after a later tsanAcquire(a). No-ops in other builds.
inline void tsanRelease(const void* address) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(address));
#else
  (void)address;
#endif
}
inline void tsanAcquire(const void* address) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(address));
#else
  (void)address;
#endif
}

/// Calls body(sub-range) over `range` in parallel; the range's grain size is the smallest sub-range.
template <typename Index, typename Body>
void parallelFor(const tbb::blocked_range<Index>& range, const Body& body) {
  const char edges[2] = {0, 0};  // their addresses: the fork, the join
  tsanRelease(&edges[0]);
  tbb::parallel_for(range, [&](const tbb::blocked_range<Index>& part) {
    tsanAcquire(&edges[0]);
    body(part);
    tsanRelease(&edges[1]);
  });
  tsanAcquire(&edges[1]);
}

/// Calls body(i) for every i in [first, last) in parallel, one index per task at least (for bodies
/// that each do much work: a scene, a pair, an object).
template <typename Index, typename Body>
void parallelFor(Index first, Index last, const Body& body) {
  if (!(first < last)) return;
  parallelFor(tbb::blocked_range<Index>(first, last, 1), [&](const tbb::blocked_range<Index>& part) {
    for (Index i = part.begin(); i != part.end(); ++i) body(i);
  });
}

}  // namespace aff
