#pragma once
/// Counts heap allocations (malloc, calloc, realloc, aligned variants and every
/// operator new) made by the current thread while an AllocGuard is alive. Linking
/// `ramo_alloc_guard` replaces the allocator entry points of the test executable; the
/// real work is forwarded to glibc's __libc_* functions. Not usable with ASan (which
/// owns malloc itself), so sanitizer builds skip the allocation tests.

#include <cstddef>

namespace ramo::test {

class AllocGuard {
 public:
  AllocGuard();
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;

  /// Allocations by this thread since construction.
  [[nodiscard]] long allocations() const;
  /// Bytes requested by this thread since construction.
  [[nodiscard]] std::size_t bytes() const;

 private:
  long start_count_;
  std::size_t start_bytes_;
  bool outer_;
};

}  // namespace ramo::test
