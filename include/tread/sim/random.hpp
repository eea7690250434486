#pragma once
/**
 * @file
 * A small seeded random source whose output is the same on every IEEE-754 platform, for the
 * simulator's sensor noise. std::normal_distribution is not used because each standard library
 * implements it differently; std::log is not used because libm implementations may differ in the
 * last bit. Everything here is built from +, -, *, /, std::fma and std::sqrt, which IEEE-754
 * rounds exactly (docs/derivations/drivetrain_sim.md, eq. 20-22).
 */
#include <array>
#include <cstdint>

namespace tread {

/**
 * One step of SplitMix64 (Steele, Lea and Flood, 2014): advances state and returns the next
 * 64-bit output. Used to expand a seed into a xoshiro256** state.
 */
std::uint64_t splitmix64(std::uint64_t& state) noexcept;

/**
 * Natural logarithm of a positive finite x, correct to about 1 ulp, computed identically on every
 * IEEE-754 platform (frexp and an atanh series evaluated with std::fma; eq. 21).
 * @return ln(x); -inf for 0; NaN for negative or NaN input; +inf for +inf.
 */
double portable_log(double x) noexcept;

/**
 * xoshiro256** (Blackman and Vigna, 2018) seeded through SplitMix64, with uniform and standard
 * normal draws (Marsaglia's polar form of the Box-Muller transform, eq. 22). Same seed, same
 * sequence, on every platform.
 * @code
 * tread::SeededRandom rng(42);
 * double u = rng.uniform();  // [0, 1)
 * double n = rng.normal();   // mean 0, standard deviation 1
 * @endcode
 */
class SeededRandom {
 public:
  /** A generator whose whole sequence is fixed by seed. */
  explicit SeededRandom(std::uint64_t seed = 0) noexcept;

  /** The next 64 random bits. */
  std::uint64_t next_u64() noexcept;
  /** A uniform draw from [0, 1) with 53 random bits. */
  double uniform() noexcept;
  /** A standard normal draw (mean 0, standard deviation 1). */
  double normal() noexcept;

 private:
  std::array<std::uint64_t, 4> state_{};
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tread
