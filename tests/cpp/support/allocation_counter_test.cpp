#include "allocation_counter.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

TEST(AllocationCounter, SeesHeapAllocations) {
  tread::testing::AllocationCounter counter;
  auto block = std::make_unique<std::vector<double>>(100);
  EXPECT_GE(counter.count(), 2u);
}

TEST(AllocationCounter, SeesNothingWhenNothingAllocates) {
  std::vector<double> values(10, 1.0);
  tread::testing::AllocationCounter counter;
  double total = 0.0;
  for (double v : values) total += v;
  EXPECT_EQ(total, 10.0);
  EXPECT_EQ(counter.count(), 0u);
}
