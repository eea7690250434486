#include "tread/error.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace tread {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void throw_invalid(std::string_view parameter, std::string_view rule, double value,
                   std::optional<std::size_t> index) {
  std::string message;
  message.append(parameter).append(" must be ").append(rule).append(", got ");
  message.append(format_number(value));
  if (index) message.append(" (waypoint ").append(std::to_string(*index)).append(")");
  throw InvalidArgument(message);
}

void throw_invalid_message(const std::string& message) { throw InvalidArgument(message); }

void require_finite(std::string_view parameter, double value, std::optional<std::size_t> index) {
  if (!std::isfinite(value)) throw_invalid(parameter, "finite", value, index);
}

void require_positive(std::string_view parameter, double value, std::optional<std::size_t> index) {
  if (!(std::isfinite(value) && value > 0.0)) throw_invalid(parameter, "finite and > 0", value, index);
}

void require_non_negative(std::string_view parameter, double value,
                          std::optional<std::size_t> index) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw_invalid(parameter, "finite and >= 0", value, index);
  }
}

void require_in_range(std::string_view parameter, double value, double lo, double hi,
                      std::optional<std::size_t> index) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    std::string rule = "finite and in [" + format_number(lo) + ", " + format_number(hi) + "]";
    throw_invalid(parameter, rule, value, index);
  }
}

}  // namespace tread
