// Interposes the glibc allocator in the test executable: every malloc,
// calloc, realloc and aligned allocation (Eigen's aligned_malloc calls
// std::malloc; libstdc++'s operator new calls malloc) is forwarded to glibc's
// own __libc_* entry points and counted while counting is on.
#include "tests/support/alloc_counter.h"

#include <cerrno>
#include <cstddef>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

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

extern "C" {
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

namespace navd::test {

void start_counting_allocations() {
  t_count = 0;
  t_counting = true;
}

long stop_counting_allocations() {
  t_counting = false;
  return t_count;
}

}  // namespace navd::test
