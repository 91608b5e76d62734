#pragma once
/// \file lanes.hpp
/// Four-lane vectors (GCC vector extensions) for the kernels that solve four problems at once
/// (closest_batch.cpp, the grid walk, the XPBD lanes), and NP_LANES_CLONES, which compiles such
/// a kernel for AVX2 as well as the SSE2 default on x86-64 (picked at load time). Each lane does
/// the scalar code's operations in the scalar code's order: the project builds with
/// -ffp-contract=off, so lanes and scalar code give the same bits. A kernel must not pass these
/// types by value to another function (the ABI differs between the clones).

#include <cstdint>

namespace np::sim::lanes {
typedef double V4 __attribute__((vector_size(32), may_alias));  ///< four doubles
typedef long long M4 __attribute__((vector_size(32)));           ///< masks of V4 comparisons
typedef std::int32_t I4 __attribute__((vector_size(16)));        ///< four 32-bit integers
}  // namespace np::sim::lanes

// Not under ThreadSanitizer: the clones' ifunc resolver is instrumented and runs while the
// dynamic loader relocates, before the TSan runtime is up (the program dies before main). The
// default clone gives the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define NP_LANES_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define NP_LANES_CLONES
#endif
