#pragma once
/**
 * @file
 * The one exception type tread throws, and the helpers that build its messages.
 *
 * Every planning-time or construction-time check goes through these helpers so that messages
 * read the same everywhere: "<parameter> must be <rule>, got <value>" plus, where it applies,
 * the waypoint index. Python sees tread::InvalidArgument as ValueError.
 */
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tread {

/** Thrown for invalid planning-time or construction-time input. Never thrown at tick time. */
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const std::string& message) : std::invalid_argument(message) {}
};

/** Shortest round-trip decimal text of a double ("1.5", "-0.001", "nan", "inf"). */
std::string format_number(double value);

/**
 * Throws InvalidArgument with the uniform message
 * "<parameter> must be <rule>, got <value>[ (waypoint <index>)]".
 * @param parameter the user-facing name of the parameter, e.g. "max_velocity".
 * @param rule what the value must satisfy, e.g. "finite and > 0".
 * @param value the offending value.
 * @param index the waypoint (or element) index, when the value belongs to one.
 * @throws InvalidArgument always.
 */
[[noreturn]] void throw_invalid(std::string_view parameter, std::string_view rule, double value,
                                std::optional<std::size_t> index = std::nullopt);

/** Throws InvalidArgument with a free-form message (for rules that are not about one number). */
[[noreturn]] void throw_invalid_message(const std::string& message);

/** Throws unless value is finite. @throws InvalidArgument "<parameter> must be finite, got nan". */
void require_finite(std::string_view parameter, double value,
                    std::optional<std::size_t> index = std::nullopt);

/** Throws unless value is finite and > 0. */
void require_positive(std::string_view parameter, double value,
                      std::optional<std::size_t> index = std::nullopt);

/** Throws unless value is finite and >= 0. */
void require_non_negative(std::string_view parameter, double value,
                          std::optional<std::size_t> index = std::nullopt);

/** Throws unless value is finite and lo <= value <= hi. */
void require_in_range(std::string_view parameter, double value, double lo, double hi,
                      std::optional<std::size_t> index = std::nullopt);

}  // namespace tread
