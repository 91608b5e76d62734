#pragma once
/// \file np_assert.hpp
/// NP_ASSERT(cond): a programmer-error check (STYLE: user errors are values, programmer errors
/// are asserts). On failure it prints `file:line: NP_ASSERT(cond) failed` to stderr and aborts.
///
/// On in every build but the release preset's (benchmarks): CMake's NP_ASSERTS option, OFF
/// there, defines NP_ASSERTS_OFF. It is not keyed on NDEBUG, which RelWithDebInfo (the default
/// and CI builds) also defines, so the builds that run the tests check the conditions.
///
/// Header-only and standard library only, so that the pure cores (bake/sim, player/model) may
/// use it without linking anything: the include check (tests/check_includes.cmake) allows this one
/// header from outside their own folders. Keep it out of innermost per-element loops; guard the
/// offsets, ranges and counts those loops are given.

#include <cstdio>
#include <cstdlib>

namespace np::detail {

[[noreturn]] inline void assert_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: NP_ASSERT(%s) failed\n", file, line, expr);
  std::fflush(stderr);
  std::abort();
}

}  // namespace np::detail

#if defined(NP_ASSERTS_OFF)
// Unevaluated, so the condition's names still count as used and it still has to compile.
#define NP_ASSERT(cond) static_cast<void>(sizeof(static_cast<bool>(cond)))
#else
#define NP_ASSERT(cond) \
  (static_cast<bool>(cond) ? static_cast<void>(0) : ::np::detail::assert_failed(#cond, __FILE__, __LINE__))
#endif
