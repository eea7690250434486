#pragma once
/**
 * @file
 * Search in sorted keys starting from a hint: the per-tick lookups of a follower move a little
 * each tick, so galloping outward from the last answer costs O(1) instead of the O(log n) of a
 * binary search over the whole path (and touches a few cache lines instead of log n of them).
 */
#include <cstddef>

namespace tread::detail {

/**
 * The last index i in [0, n) with key(i) <= x (key(i) < x when strict), or 0 if there is none,
 * for keys sorted ascending. Gallops outward from hint, then bisects the bracket it found:
 * O(log d) where d is the distance of the answer from hint, O(log n) at worst.
 * @param n number of keys, >= 1. @param key callable: key(i) for i in [0, n).
 */
template <class KeyAt>
std::size_t last_index_at_or_below(std::size_t n, const KeyAt& key, double x, std::size_t hint,
                                   bool strict = false) noexcept {
  const auto below = [&](std::size_t i) { return strict ? key(i) < x : key(i) <= x; };
  if (n <= 1 || !below(0)) return 0;
  if (hint >= n) hint = n - 1;
  std::size_t lo = 0;  // below(lo) holds
  std::size_t hi = n;  // below(hi) fails, or hi == n
  if (below(hint)) {
    lo = hint;
    std::size_t step = 1;
    while (lo + step < n && below(lo + step)) {
      lo += step;
      step *= 2;
    }
    hi = lo + step < n ? lo + step : n;
  } else {
    hi = hint;
    std::size_t step = 1;
    while (hi >= step + 1 && !below(hi - step)) {
      hi -= step;
      step *= 2;
    }
    lo = hi > step ? hi - step : 0;
  }
  // Invariant: below(lo), and hi == n or !below(hi).
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (below(mid)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

}  // namespace tread::detail
