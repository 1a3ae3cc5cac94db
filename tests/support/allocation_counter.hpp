#pragma once
// Counts every heap allocation of the program, so a test or a soak run can
// show that a block allocates nothing per frame after warm-up. The
// replacement operators below are program-wide definitions (the standard
// forbids them inline): include this header in exactly one translation unit
// of a program. Counting only: other code in the program is unaffected.
#include <atomic>
#include <cstdlib>
#include <new>

namespace travkit_testing {

inline std::atomic<long long>& allocation_count() noexcept {
  static std::atomic<long long> count{0};
  return count;
}

/// Allocations made since construction: `AllocationWindow w; run(); w.count()`.
class AllocationWindow {
 public:
  AllocationWindow() noexcept : start_(allocation_count().load(std::memory_order_relaxed)) {}
  [[nodiscard]] long long count() const noexcept { return allocation_count().load(std::memory_order_relaxed) - start_; }

 private:
  long long start_;
};

}  // namespace travkit_testing

// Every unaligned form is replaced, so each new pairs with its delete
// through malloc and free (ASan reports a mixed pair as a mismatch).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  travkit_testing::allocation_count().fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  travkit_testing::allocation_count().fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
