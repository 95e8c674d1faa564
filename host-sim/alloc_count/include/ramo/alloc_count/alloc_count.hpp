#pragma once
/// Counting heap allocations of one thread (issue 20, "the house"): the one copy used by the
/// allocation tests (tests/alloc, through ramo::test::AllocGuard) and by `ramo bench` (the
/// allocations inside the timed cycles, docs/bench.md).
///
/// Linking `ramo::alloc_count` replaces the allocator entry points of the executable (malloc,
/// calloc, realloc, free, aligned_alloc, memalign, posix_memalign and every operator new /
/// delete); the real work is forwarded to glibc's __libc_* functions. The replacements are
/// inert until a Scope is alive somewhere in the process: each allocation then costs one
/// relaxed atomic load and a branch more than glibc's own, and counts nothing. Only the
/// threads with a live Scope count, and only their own allocations.
///
/// Sanitizer builds (ASan, TSan own malloc themselves) compile the library without the
/// replacements. Under ASan a Scope counts through the sanitizer's malloc hook instead
/// (__sanitizer_install_malloc_and_free_hooks: every allocation ASan's allocator serves, the
/// same calls as above); under TSan a Scope counts nothing and hookWorks() is false.
///
/// Never linked into ramo-firmware (tests/contract/firmware_symbols.cmake checks it).

#include <cstddef>

namespace ramo::alloc_count {

/// Counts the allocations (and the bytes requested) of the constructing thread while alive.
/// Scopes nest: each counts everything of its thread from its construction on, so an outer
/// one includes what an inner one saw. Not copyable; destroy on the constructing thread.
class Scope {
 public:
  Scope();
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

  /// Allocation calls by this thread since construction (realloc counts as one).
  [[nodiscard]] long allocations() const;
  /// Bytes requested by this thread since construction.
  [[nodiscard]] std::size_t bytes() const;
  /// True when no other Scope of this thread was alive at construction.
  [[nodiscard]] bool outermost() const { return outermost_; }

 private:
  long start_count_;
  std::size_t start_bytes_;
  bool outermost_;
};

/// True when the counting replacements are linked in and see both a C allocation (malloc)
/// and C++ ones (operator new of an object and of a std::vector's buffer) on this thread: a
/// self-test, it allocates and frees three blocks. False in sanitizer builds.
[[nodiscard]] bool hookWorks();

}  // namespace ramo::alloc_count
