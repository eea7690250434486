#include "tread/detail/sorted_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

std::size_t reference(const std::vector<double>& keys, double x, bool strict) {
  const auto it = strict ? std::lower_bound(keys.begin(), keys.end(), x)
                         : std::upper_bound(keys.begin(), keys.end(), x);
  const auto count = static_cast<std::size_t>(it - keys.begin());
  return count == 0 ? 0 : count - 1;
}

}  // namespace

TEST(SortedSearch, MatchesBinarySearchFromAnyHint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.0, 1.0);
  for (std::size_t n : {1u, 2u, 3u, 10u, 1000u}) {
    std::vector<double> keys(n);
    double k = 0.0;
    for (double& key : keys) key = (k += step(rng) < 0.2 ? 0.0 : step(rng));  // with repeats
    const auto at = [&](std::size_t i) { return keys[i]; };
    std::uniform_real_distribution<double> query(-1.0, k + 1.0);
    std::uniform_int_distribution<std::size_t> hint(0, n + 3);
    for (int i = 0; i < 2000; ++i) {
      const double x = i % 7 == 0 ? keys[hint(rng) % n] : query(rng);
      for (bool strict : {false, true}) {
        ASSERT_EQ(tread::detail::last_index_at_or_below(n, at, x, hint(rng), strict),
                  reference(keys, x, strict))
            << "n " << n << " x " << x << " strict " << strict;
      }
    }
  }
}

TEST(SortedSearch, VisitsFewKeysWhenTheAnswerIsNearTheHint) {
  std::vector<double> keys(100000);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = static_cast<double>(i) * 0.005;
  std::size_t visits = 0;
  const auto at = [&](std::size_t i) {
    ++visits;
    return keys[i];
  };
  std::size_t hint = 5000;
  for (int tick = 0; tick < 100; ++tick) {
    visits = 0;
    hint = tread::detail::last_index_at_or_below(keys.size(), at, 25.0 + 0.01 * tick + 0.001, hint);
    EXPECT_LE(visits, 8u);
  }
}
