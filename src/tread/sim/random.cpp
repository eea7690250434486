#include "tread/sim/random.hpp"

#include <cmath>
#include <limits>

namespace tread {
namespace {

constexpr std::uint64_t rotate_left(std::uint64_t x, int k) noexcept {
  return (x << k) | (x >> (64 - k));
}

constexpr double kLn2 = 0.69314718055994530942;
constexpr double kSqrtHalf = 0.70710678118654752440;

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  state += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double portable_log(double x) noexcept {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (std::isinf(x)) return x;
  // eq. 21: x = m 2^e with m in [√½, √2), ln x = e ln 2 + 2 atanh(z), z = (m - 1) / (m + 1),
  // |z| <= 0.172. The series 2 (z + z³/3 + z⁵/5 + ...) is summed to z^23, below 1e-18 relative.
  int exponent = 0;
  double m = std::frexp(x, &exponent);  // exact; m in [0.5, 1)
  if (m < kSqrtHalf) {
    m *= 2.0;  // exact
    exponent -= 1;
  }
  const double z = (m - 1.0) / (m + 1.0);
  const double z2 = z * z;
  // Horner from the highest odd term; std::fma makes the rounding independent of whether the
  // compiler would have contracted a multiply-add.
  double sum = 1.0 / 23.0;
  for (int k = 10; k >= 0; --k) sum = std::fma(sum, z2, 1.0 / (2.0 * k + 1.0));
  const double log_m = 2.0 * z * sum;
  return std::fma(static_cast<double>(exponent), kLn2, log_m);
}

SeededRandom::SeededRandom(std::uint64_t seed) noexcept {
  std::uint64_t s = seed;
  for (auto& word : state_) word = splitmix64(s);
}

std::uint64_t SeededRandom::next_u64() noexcept {
  // xoshiro256**: output scrambler rotl(s1 * 5, 7) * 9, then the linear state update.
  const std::uint64_t result = rotate_left(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotate_left(state_[3], 45);
  return result;
}

double SeededRandom::uniform() noexcept {
  // The top 53 bits as an integer times 2^-53: exact, in [0, 1).
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

double SeededRandom::normal() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  // eq. 22: a point uniform in the unit disk (rejection), then scale by sqrt(-2 ln s / s).
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;  // 2 * uniform() is exact, so contraction cannot change this
    v = 2.0 * uniform() - 1.0;
    s = std::fma(u, u, v * v);
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * portable_log(s) / s);
  spare_normal_ = v * scale;
  has_spare_ = true;
  return u * scale;
}

}  // namespace tread
