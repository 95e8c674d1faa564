// The counting allocator (alloc_count.hpp). One copy for the allocation tests and `ramo bench`
// (issue 20: the same hook stood in host-sim/cli/cmd_bench.cpp and tests/alloc/alloc_guard.cpp).
//
// Why a link-time replacement that is inert, rather than no hook in `ramo` outside `bench`:
// glibc >= 2.34 has no __malloc_hook, and mallinfo2() gives bytes in use, not the number of
// calls, so seeing every allocation of a thread in-process needs the executable's own
// malloc. `ramo bench` is a subcommand of the one `ramo` binary (its tests and the docs call
// it so); splitting it into its own executable or re-executing under LD_PRELOAD would change
// that interface, or depend on where a preload library is installed (and on qemu in the cross
// build). So every `ramo` subcommand runs with these entry points, but until a Scope is alive
// in the process each call adds one relaxed load of g_live_scopes and a never-taken branch to
// glibc's own malloc, and counts nothing (t_depth is not even read).
#include "ramo/alloc_count/alloc_count.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <vector>

// Three builds: the replaced entry points below (RAMO_ALLOC_COUNT_HOOK); under ASan, whose
// allocator owns malloc, its malloc hook instead (RAMO_ALLOC_COUNT_ASAN: the sanitizer calls
// it for every allocation its allocator serves, malloc to aligned operator new, so the asan
// preset runs the allocation tests with the same count); under TSan no count.
#if defined(__SANITIZE_ADDRESS__)
#define RAMO_ALLOC_COUNT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAMO_ALLOC_COUNT_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RAMO_ALLOC_COUNT_HOOK 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define RAMO_ALLOC_COUNT_HOOK 0
#endif
#endif
#ifndef RAMO_ALLOC_COUNT_HOOK
#define RAMO_ALLOC_COUNT_HOOK 1
#endif
#ifndef RAMO_ALLOC_COUNT_ASAN
#define RAMO_ALLOC_COUNT_ASAN 0
#endif

namespace {
std::atomic<int> g_live_scopes{0};  // Scopes alive in the process, all threads
thread_local int t_depth = 0;       // Scopes alive on this thread
thread_local long t_count = 0;      // allocations of this thread while t_depth > 0
thread_local std::size_t t_bytes = 0;

#if RAMO_ALLOC_COUNT_HOOK || RAMO_ALLOC_COUNT_ASAN
inline void note(std::size_t n) {
  // A thread sees its own increments of g_live_scopes in program order, so relaxed is enough
  // for the thread that owns a Scope; another thread's Scope only makes it read t_depth.
  if (g_live_scopes.load(std::memory_order_relaxed) == 0) return;
  if (t_depth == 0) return;
  ++t_count;
  t_bytes += n;
}
#endif

#if RAMO_ALLOC_COUNT_ASAN
// The sanitizer interface (sanitizer/allocator_interface.h, not shipped with GCC's headers).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
void onAsanMalloc(const volatile void*, std::size_t n) { note(n); }
void onAsanFree(const volatile void*) {}
// Installed before the first Scope counts (the sanitizer takes up to 5 hooks; this is one).
bool installAsanHook() { return __sanitizer_install_malloc_and_free_hooks(onAsanMalloc, onAsanFree) != 0; }
#endif
}  // namespace

#if RAMO_ALLOC_COUNT_HOOK
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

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

// operator new as libstdc++'s own (malloc, the new-handler loop, std::bad_alloc), so the C++
// allocations are counted even where the compiler would not call the library's operator new.
namespace {
void* newImpl(std::size_t n) {
  if (n == 0) n = 1;
  for (;;) {
    if (void* p = malloc(n)) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}
void* newAligned(std::size_t n, std::align_val_t al) {
  if (n == 0) n = 1;
  for (;;) {
    if (void* p = aligned_alloc(static_cast<std::size_t>(al), n)) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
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
#endif

namespace ramo::alloc_count {

Scope::Scope() : start_count_(t_count), start_bytes_(t_bytes), outermost_(t_depth == 0) {
#if RAMO_ALLOC_COUNT_ASAN
  static const bool installed = installAsanHook();  // a guarded static: allocates nothing
  (void)installed;
#endif
  ++t_depth;
  g_live_scopes.fetch_add(1, std::memory_order_relaxed);
}

Scope::~Scope() {
  g_live_scopes.fetch_sub(1, std::memory_order_relaxed);
  --t_depth;
}

long Scope::allocations() const { return t_count - start_count_; }
std::size_t Scope::bytes() const { return t_bytes - start_bytes_; }

bool hookWorks() {
#if RAMO_ALLOC_COUNT_HOOK || RAMO_ALLOC_COUNT_ASAN
  static void* volatile sink = nullptr;  // the pointers escape: no new/delete elision
  long seen = 0;
  {
    Scope s;
    auto* p = new std::vector<int>(16);
    sink = p;
    void* q = std::malloc(32);
    sink = q;
    seen = s.allocations();
    std::free(q);
    delete p;
  }
  const bool escaped = sink != nullptr;
  sink = nullptr;
  return escaped && seen >= 3;  // the vector object, its buffer, malloc
#else
  return false;
#endif
}

}  // namespace ramo::alloc_count
