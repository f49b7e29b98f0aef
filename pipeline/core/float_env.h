// Scoped control of the floating-point environment of the calling thread.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace aff {

/// While alive, results too small for a normal float are flushed to zero and subnormal inputs read
/// as zero (SSE's FTZ and DAZ bits) on this thread; the previous mode comes back on destruction.
/// The kernels sum terms like 0.3 exp(-87), whose subnormal products cost a microcode assist
/// each: the scorer ran at half speed without this. What is flushed is below 1.2e-38, far under
/// anything a sum in double or a printed score can show. A no-op where SSE is not available.
class FlushSubnormals {
 public:
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;
#if defined(__SSE__) || defined(__x86_64__)
  FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }  // FTZ | DAZ
  ~FlushSubnormals() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
#else
  FlushSubnormals() = default;
#endif
};

}  // namespace aff
