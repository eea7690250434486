#include "tread/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

using tread::SeededRandom;

TEST(SplitMix64, MatchesTheReferenceSequenceFromSeedZero) {
  // First outputs of the reference splitmix64.c (Vigna) started from state 0.
  std::uint64_t state = 0;
  EXPECT_EQ(tread::splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(tread::splitmix64(state), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(tread::splitmix64(state), 0x06c45d188009454fULL);
}

TEST(SeededRandom, MatchesTheReferenceXoshiro256StarStar) {
  // Reference xoshiro256** (Blackman and Vigna) seeded with four splitmix64 outputs, computed
  // with an independent arbitrary-precision implementation of the published algorithm.
  SeededRandom zero(0);
  EXPECT_EQ(zero.next_u64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next_u64(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next_u64(), 0x1a5f849d4933e6e0ULL);
  SeededRandom answer(42);
  EXPECT_EQ(answer.next_u64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(answer.next_u64(), 0x6104d9866d113a7eULL);
}

TEST(SeededRandom, SameSeedSameSequenceDifferentSeedDifferentSequence) {
  SeededRandom a(7), b(7), c(8);
  int differences = 0;
  for (int i = 0; i < 1000; ++i) {
    const double na = a.normal();
    EXPECT_EQ(na, b.normal());
    if (na != c.normal()) ++differences;
  }
  EXPECT_EQ(differences, 1000);
}

TEST(SeededRandom, UniformStaysInTheHalfOpenUnitInterval) {
  SeededRandom rng(3);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(SeededRandom, NormalHasUnitVarianceAndGaussianTails) {
  SeededRandom rng(11);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  int beyond_two_sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_sq += x * x;
    if (std::abs(x) > 2.0) ++beyond_two_sigma;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0, 0.015);
  // P(|X| > 2) = 0.0455 for a Gaussian.
  EXPECT_NEAR(static_cast<double>(beyond_two_sigma) / n, 0.0455, 0.002);
}

TEST(SeededRandom, NormalSequenceIsPinnedAcrossPlatforms) {
  // Reference values from an independent Python implementation of the same algorithm (exact
  // rational arithmetic for each fma, so every operation is correctly rounded). A mismatch means
  // this platform's arithmetic or the algorithm changed, which the determinism promise forbids.
  SeededRandom rng(2024);
  const double first = rng.normal();
  const double second = rng.normal();
  SeededRandom again(2024);
  EXPECT_EQ(again.normal(), first);
  EXPECT_EQ(again.normal(), second);
  EXPECT_EQ(first, 0x1.9356a7a1bbe22p-1);
  EXPECT_EQ(second, -0x1.7809adf637526p-1);
}

TEST(PortableLog, AgreesWithTheLibraryLogToAnUlp) {
  SeededRandom rng(5);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::ldexp(rng.uniform() + 0.5, static_cast<int>(rng.next_u64() % 200) - 100);
    const double expected = std::log(x);
    EXPECT_NEAR(tread::portable_log(x), expected, 4e-16 * std::max(1.0, std::abs(expected)))
        << "x = " << x;
  }
  EXPECT_EQ(tread::portable_log(1.0), 0.0);
  EXPECT_NEAR(tread::portable_log(std::numeric_limits<double>::denorm_min()), -744.4400719213812,
              1e-12);
}

TEST(PortableLog, HandlesTheEdgesLikeLog) {
  EXPECT_EQ(tread::portable_log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(tread::portable_log(-1.0)));
  EXPECT_TRUE(std::isnan(tread::portable_log(std::nan(""))));
  EXPECT_EQ(tread::portable_log(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
}
