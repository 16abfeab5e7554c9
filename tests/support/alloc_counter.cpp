// Counts heap allocations per thread. In a plain build the glibc allocator is
// interposed: every malloc, calloc, realloc and aligned allocation (Eigen's
// aligned_malloc calls std::malloc; libstdc++'s operator new calls malloc) is
// forwarded to glibc's own __libc_* entry points and counted while counting
// is on. Under AddressSanitizer or ThreadSanitizer the sanitizer owns malloc
// (interposing it as well crashes before main), so the count comes from the
// allocation hook the sanitizer runtime calls on every allocation instead.
#include "tests/support/alloc_counter.h"

#include <cerrno>
#include <cstddef>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define NAVD_SANITIZER_ALLOCATOR 1
#endif

namespace {
// Per thread, so that a test can count what one thread (the daemon's filter
// thread) allocates while others run. initial-exec: reading the flag inside
// malloc must not itself allocate (the executable's static TLS never does).
__attribute__((tls_model("initial-exec"))) thread_local bool t_counting = false;
__attribute__((tls_model("initial-exec"))) thread_local long t_count = 0;

}  // namespace

// A counted allocation: `break navd_test_counted_allocation` in gdb shows
// where it came from.
extern "C" __attribute__((noinline)) void navd_test_counted_allocation() { asm volatile(""); }

namespace {
inline void count() {
  if (!t_counting) return;
  ++t_count;
  navd_test_counted_allocation();
}
}  // namespace

#ifdef NAVD_SANITIZER_ALLOCATOR
// sanitizer/allocator_interface.h, which GCC 12 does not install; the
// function is in libasan and libtsan alike.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, std::size_t) { count(); }
void on_free(const volatile void*) {}
const int kHooksInstalled = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

namespace navd::test {

void start_counting_allocations() {
#ifdef NAVD_SANITIZER_ALLOCATOR
  (void)kHooksInstalled;
#endif
  t_count = 0;
  t_counting = true;
}

long stop_counting_allocations() {
  t_counting = false;
  return t_count;
}

}  // namespace navd::test
