#pragma once
/// The allocation tests' guard: counts the heap allocations (malloc, calloc, realloc, aligned
/// variants and every operator new) made by the current thread while an AllocGuard is alive.
/// The counting is ramo::alloc_count (host-sim/alloc_count), linked through
/// `ramo_alloc_guard`, which replaces the allocator entry points of the test executable; in
/// the alloc-check build (RAMO_ALLOC_CHECK: the asan and alloc presets) the outermost guard
/// also makes Eigen assert on any heap use. Under ASan, which owns malloc itself, the count
/// comes from the sanitizer's malloc hook (alloc_count.cpp); TSan builds skip these tests.

#include <cstddef>

#include "ramo/alloc_count/alloc_count.hpp"

#if defined(RAMO_ALLOC_CHECK)
#include <Eigen/Core>
#endif

namespace ramo::test {

class AllocGuard {
 public:
  AllocGuard() {
#if defined(RAMO_ALLOC_CHECK)
    if (count_.outermost()) Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~AllocGuard() {
#if defined(RAMO_ALLOC_CHECK)
    if (count_.outermost()) Eigen::internal::set_is_malloc_allowed(true);
#endif
  }
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;

  /// Allocations by this thread since construction.
  [[nodiscard]] long allocations() const { return count_.allocations(); }
  /// Bytes requested by this thread since construction.
  [[nodiscard]] std::size_t bytes() const { return count_.bytes(); }

 private:
  alloc_count::Scope count_;
};

}  // namespace ramo::test
