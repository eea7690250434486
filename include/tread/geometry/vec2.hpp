#pragma once
/** @file A 2-D vector in meters (or any length unit the caller keeps consistent). */
#include <cmath>

namespace tread {

/**
 * A point or displacement in the plane, meters.
 * @code
 * tread::Vec2 a{1.0, 2.0};
 * double length = (a - tread::Vec2{0.0, 0.0}).norm();
 * @endcode
 */
struct Vec2 {
  double x = 0.0;  ///< meters
  double y = 0.0;  ///< meters

  constexpr Vec2 operator+(Vec2 o) const noexcept { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const noexcept { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const noexcept { return {-x, -y}; }
  constexpr Vec2 operator*(double k) const noexcept { return {x * k, y * k}; }
  constexpr Vec2 operator/(double k) const noexcept { return {x / k, y / k}; }
  constexpr Vec2& operator+=(Vec2 o) noexcept { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) noexcept { x -= o.x; y -= o.y; return *this; }
  constexpr bool operator==(const Vec2&) const = default;

  /** Dot product. */
  constexpr double dot(Vec2 o) const noexcept { return x * o.x + y * o.y; }
  /** z component of the 3-D cross product (positive when o is counter-clockwise of this). */
  constexpr double cross(Vec2 o) const noexcept { return x * o.y - y * o.x; }
  /** Euclidean length. */
  double norm() const noexcept { return std::hypot(x, y); }
  /** Squared length (no square root). */
  constexpr double squared_norm() const noexcept { return x * x + y * y; }
  /** This vector rotated counter-clockwise by angle radians. */
  Vec2 rotated(double angle) const noexcept {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return {c * x - s * y, s * x + c * y};
  }
};

constexpr Vec2 operator*(double k, Vec2 v) noexcept { return v * k; }

/** Distance between two points, meters. */
inline double distance(Vec2 a, Vec2 b) noexcept { return (a - b).norm(); }

/** Linear interpolation a + t (b - a), the building block of De Casteljau's algorithm. */
constexpr Vec2 lerp(Vec2 a, Vec2 b, double t) noexcept { return a + (b - a) * t; }

}  // namespace tread
