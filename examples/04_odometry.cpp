// 04_odometry: the pose from drive encoders (with and without an IMU) and from tracking wheels,
// fed the readings of a robot driving a quarter circle. Twin of 04_odometry.py.
#include <cmath>
#include <cstdio>
#include <limits>

#include "tread/geometry/angle.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/odometry/tracking_wheel_odometry.hpp"

namespace {

constexpr double kRadius = 1.0;       // m, the arc the robot drives (center at (0, 1))
constexpr double kSpeed = 1.0;        // m/s
constexpr double kTrackWidth = 0.30;  // m
constexpr double kDt = 0.01;          // s
constexpr int kTicks = 157;           // 1.57 s: a quarter circle

// What an encoder reports: the wheel's travel rounded to whole ticks (360 per revolution), m.
double encoder(double meters, double wheel_diameter_in) {
  const double meters_per_tick = tread::kPi * tread::in_to_m(wheel_diameter_in) / 360.0;
  return std::round(meters / meters_per_tick) * meters_per_tick;
}

void report(const char* label, const tread::Pose2& pose, const tread::Pose2& truth) {
  std::printf("%-18s (%.4f, %.4f, %.4f rad), error %.2f mm, %.2f mrad\n", label, pose.x, pose.y,
              pose.heading, 1000.0 * std::hypot(pose.x - truth.x, pose.y - truth.y),
              1000.0 * std::abs(tread::angle_difference(pose.heading, truth.heading)));
}

}  // namespace

int main() {
  tread::EncoderOdometry wheels_only({.track_width = kTrackWidth});
  tread::EncoderOdometry with_imu({.track_width = kTrackWidth}, {}, 0.0, 0.0, /*heading=*/0.0);
  // Tracking wheels 12 cm either side of the center, a sideways one 5 cm behind it.
  tread::TrackingWheelOdometry tracking(
      {.parallel_offset = 0.12, .second_parallel_offset = -0.12, .perpendicular_offset = -0.05});
  int rejected = 0;
  double theta = 0.0;
  for (int tick = 1; tick <= kTicks; ++tick) {
    theta = kSpeed * tick * kDt / kRadius;  // rad turned so far
    // Each wheel at lateral offset y travels (R - y) theta; 3.25 in drive wheels.
    double left = encoder((kRadius - kTrackWidth / 2) * theta, 3.25);
    const double right = encoder((kRadius + kTrackWidth / 2) * theta, 3.25);
    if (tick == 80) left = std::numeric_limits<double>::quiet_NaN();  // a dropped reading
    wheels_only.update(left, right, kDt);
    if (!with_imu.update(left, right, kDt, /*heading=*/theta).accepted()) ++rejected;
    // 2.75 in tracking wheels; the sideways wheel moves b theta for a wheel b ahead of the center.
    tracking.update({.parallel = encoder((kRadius - 0.12) * theta, 2.75),
                     .second_parallel = encoder((kRadius + 0.12) * theta, 2.75),
                     .perpendicular = encoder(-0.05 * theta, 2.75)},
                    kDt);
  }
  const tread::Pose2 truth{kRadius * std::sin(theta), kRadius * (1.0 - std::cos(theta)), theta};
  std::printf("after %.2f s on a %.1f m arc the robot is at (%.4f, %.4f, %.4f rad)\n", kTicks * kDt,
              kRadius, truth.x, truth.y, truth.heading);
  report("encoders:", wheels_only.pose(), truth);
  report("encoders + IMU:", with_imu.pose(), truth);
  report("tracking wheels:", tracking.pose(), truth);
  const tread::OdometryOutput& out = with_imu.output();
  std::printf("rejected readings: %d; speed %.3f m/s, turn rate %.3f rad/s\n", rejected,
              out.velocity_robot.x, out.angular_velocity);
  return 0;
}
