#include "alloc_guard.hpp"

#include <cerrno>
#include <cstdlib>
#include <new>

#if defined(RAMO_ALLOC_CHECK)
#include <Eigen/Core>
#endif

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
thread_local long g_count = 0;
thread_local std::size_t g_bytes = 0;
thread_local int g_depth = 0;

inline void note(std::size_t n) {
  ++g_count;
  g_bytes += n;
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note(a * b);
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note(n);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* aligned_alloc(std::size_t al, std::size_t n) {
  note(n);
  return __libc_memalign(al, n);
}
void* memalign(std::size_t al, std::size_t n) {
  note(n);
  return __libc_memalign(al, n);
}
int posix_memalign(void** out, std::size_t al, std::size_t n) {
  note(n);
  void* p = __libc_memalign(al, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace {
void* newImpl(std::size_t n) {
  void* p = malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* newAligned(std::size_t n, std::align_val_t al) {
  void* p = aligned_alloc(static_cast<std::size_t>(al), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return newImpl(n); }
void* operator new[](std::size_t n) { return newImpl(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void* operator new(std::size_t n, std::align_val_t al) { return newAligned(n, al); }
void* operator new[](std::size_t n, std::align_val_t al) { return newAligned(n, al); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }

namespace ramo::test {

AllocGuard::AllocGuard() : start_count_(g_count), start_bytes_(g_bytes), outer_(g_depth == 0) {
  ++g_depth;
#if defined(RAMO_ALLOC_CHECK)
  // In the alloc-check build Eigen also asserts on any heap use inside the guard.
  if (outer_) Eigen::internal::set_is_malloc_allowed(false);
#endif
}

AllocGuard::~AllocGuard() {
  --g_depth;
#if defined(RAMO_ALLOC_CHECK)
  if (outer_) Eigen::internal::set_is_malloc_allowed(true);
#endif
}

long AllocGuard::allocations() const { return g_count - start_count_; }
std::size_t AllocGuard::bytes() const { return g_bytes - start_bytes_; }

}  // namespace ramo::test
