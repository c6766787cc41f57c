// The allocation counter of allocation_counter.hpp: the executable's malloc family interposes
// glibc's and forwards to its __libc_ entry points.
#include "allocation_counter.hpp"

#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FF_NO_ALLOC_COUNTING 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define FF_NO_ALLOC_COUNTING 1
#endif
#endif

namespace {
std::atomic<long> g_allocations{0};
}

namespace ff::test_alloc {
long count() { return g_allocations.load(std::memory_order_relaxed); }
bool counting_available() {
#if defined(FF_NO_ALLOC_COUNTING) || !defined(__GLIBC__)
  return false;
#else
  return true;
#endif
}
}  // namespace ff::test_alloc

#if !defined(FF_NO_ALLOC_COUNTING) && defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif
