#pragma once
// Counts calls to the global operator new in the test binary, so a test can prove that a
// per-tick call allocates nothing:
//   tread::testing::AllocationCounter counter;
//   follower.update(...);
//   EXPECT_EQ(counter.count(), 0u);
#include <cstddef>

namespace tread::testing {

/** Number of global operator new calls since the program started. */
std::size_t allocations_so_far() noexcept;

/** Counts allocations made between its construction and count(). */
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(allocations_so_far()) {}
  std::size_t count() const noexcept { return allocations_so_far() - start_; }

 private:
  std::size_t start_;
};

}  // namespace tread::testing
