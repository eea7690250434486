// Shared pieces of the libFuzzer harnesses: turning bytes into the numbers a caller could pass,
// and the properties every harness asserts (a violated property aborts, so libFuzzer keeps the
// input as a crash). See docs/reliability.md, "Fuzzing".
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tread/error.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"

namespace tread::fuzz {

/** The inputs of the current run, printed when a property fails (the reproducer's values). */
inline std::string& context() {
  static std::string text;
  return text;
}

/** Record a named input value for the failure report. */
inline void note(std::string_view name, double value) {
  char text[48];
  std::snprintf(text, sizeof text, "=%.17g ", value);
  context().append(name).append(text);
  static const bool trace = std::getenv("TREAD_FUZZ_TRACE") != nullptr;  // for a hang's inputs
  if (trace) std::fprintf(stderr, "%.*s%s\n", static_cast<int>(name.size()), name.data(), text);
}

/** Abort with a message: libFuzzer records the input that got here as a crash. */
[[noreturn]] inline void fail(std::string_view property, std::string_view detail = {}) {
  std::fprintf(stderr, "property violated: %.*s %.*s\ninputs: %s\n", static_cast<int>(property.size()),
               property.data(), static_cast<int>(detail.size()), detail.data(), context().c_str());
  std::abort();
}

inline void require_finite(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    char text[64];
    std::snprintf(text, sizeof text, "= %g", value);
    fail(what, text);
  }
}

/** Numbers from the fuzzer's bytes: mostly a caller's typical range, often an edge case (0, a
 * denormal, 1e-300, 1e300, the largest double, inf, NaN), sometimes raw bits. */
class Numbers {
 public:
  Numbers(const std::uint8_t* data, std::size_t size) : in_(data, size) {}

  bool empty() { return in_.remaining_bytes() == 0; }
  bool flag() { return in_.ConsumeBool(); }
  template <typename T>
  T integer(T lo, T hi) { return in_.ConsumeIntegralInRange<T>(lo, hi); }

  /** Any double, edge cases included (NaN and infinities). */
  double any() {
    static constexpr double kEdges[] = {0.0, -0.0, 1.0, -1.0, 5e-324, -5e-324, 1e-300, 1e-12, 1e-9,
                                        1e-6, 1e6, 1e12, 1e300, -1e300,
                                        std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::quiet_NaN()};
    switch (in_.ConsumeIntegralInRange<int>(0, 7)) {
      case 0:
        return kEdges[in_.ConsumeIntegralInRange<std::size_t>(0, std::size(kEdges) - 1)];
      case 1:
        return in_.ConsumeFloatingPoint<double>();  // raw: any finite or special value
      default:
        return typical(-10.0, 10.0);
    }
  }

  /** A finite double: typical mostly, sometimes tiny or huge (never NaN or infinite). */
  double finite() {
    const double value = any();
    return std::isfinite(value) ? value : typical(-10.0, 10.0);
  }

  /** A finite value in [lo, hi]. */
  double typical(double lo, double hi) { return in_.ConsumeFloatingPointInRange<double>(lo, hi); }

  /** A finite value, or (one time in eight) an edge case: for fields that are usually set well. */
  double mostly(double lo, double hi) { return in_.ConsumeIntegralInRange<int>(0, 7) == 0 ? any() : typical(lo, hi); }

  std::vector<Vec2> points(std::size_t max_count, bool finite_only) {
    const auto n = in_.ConsumeIntegralInRange<std::size_t>(0, max_count);
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back({coordinate(finite_only), coordinate(finite_only)});
    return out;
  }

  std::vector<Pose2> poses(std::size_t max_count, bool finite_only) {
    const auto n = in_.ConsumeIntegralInRange<std::size_t>(0, max_count);
    std::vector<Pose2> out;
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back({coordinate(finite_only), coordinate(finite_only),
                     finite_only ? typical(-7.0, 7.0) : mostly(-7.0, 7.0)});
    }
    return out;
  }

 private:
  double coordinate(bool finite_only) { return finite_only ? (flag() ? typical(-20.0, 20.0) : finite()) : mostly(-20.0, 20.0); }

  FuzzedDataProvider in_;
};

/** True for a double that is finite; for vectors of them, all. */
inline bool all_finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/** Run a planning-time call: it either returns or throws tread::InvalidArgument with a message.
 * Any other exception violates the contract. Returns true when the call returned. */
template <typename F>
bool plans(F&& call) {
  try {
    call();
    return true;
  } catch (const tread::InvalidArgument& error) {
    if (std::string_view(error.what()).empty()) fail("InvalidArgument without a message");
    return false;
  } catch (const std::exception& error) {
    fail("an exception other than tread::InvalidArgument:", error.what());
  } catch (...) {
    fail("a non-std exception");
  }
}

}  // namespace tread::fuzz
