#pragma once
/// @file
/// Counts heap allocations made by the whole process (this test binary and every shared
/// library it calls) while a fence is active, by interposing malloc/calloc/realloc (glibc's
/// __libc_* functions do the work). Include it in exactly one source file of a test binary.
/// Under WBP_CHECK_NO_MALLOC the fence also switches off Eigen's run-time malloc permission.

#include <cstddef>

// Under the sanitizers (WBP_SANITIZE) there is no counter: ASan replaces malloc itself, and a
// second replacement aborts the test binary at start-up. The tests skip with this reason.
#if defined(WBP_SANITIZED)
#define WBP_NO_ALLOCATION_COUNTER_REASON                                                   \
  "allocation counting is off in sanitizer builds (WBP_SANITIZE): its malloc replacement " \
  "conflicts with AddressSanitizer's"
#elif !defined(__GLIBC__)
#define WBP_NO_ALLOCATION_COUNTER_REASON "allocation counting needs glibc"
#endif

#if defined(__GLIBC__) && !defined(WBP_SANITIZED)
#define WBP_HAVE_ALLOCATION_COUNTER 1
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
}
#endif

#ifdef WBP_CHECK_NO_MALLOC
#include <Eigen/Core>
#endif

namespace wbp::testing {

/// Number of allocations counted while fenced (process-wide).
inline int& FencedAllocations() {
  static int count = 0;
  return count;
}
inline bool& AllocationFenceActive() {
  static bool active = false;
  return active;
}

/// Counts allocations during its lifetime.
class AllocationFence {
 public:
  AllocationFence() {
    FencedAllocations() = 0;
    AllocationFenceActive() = true;
#ifdef WBP_CHECK_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~AllocationFence() { Stop(); }
  /// Ends the fence and returns the number of allocations seen.
  int Stop() {
#ifdef WBP_CHECK_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(true);
#endif
    AllocationFenceActive() = false;
    return FencedAllocations();
  }
};

}  // namespace wbp::testing

#if defined(WBP_HAVE_ALLOCATION_COUNTER)
extern "C" {
void* malloc(size_t size) {
  if (wbp::testing::AllocationFenceActive()) ++wbp::testing::FencedAllocations();
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  if (wbp::testing::AllocationFenceActive()) ++wbp::testing::FencedAllocations();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, size_t size) {
  if (wbp::testing::AllocationFenceActive()) ++wbp::testing::FencedAllocations();
  return __libc_realloc(pointer, size);
}
}
#endif
