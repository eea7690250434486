#pragma once
/**
 * @file
 * The robot's hardware as autonomous.cpp sees it: five functions in SI units. Implement them
 * once for your robot; the routine uses nothing else, so it also runs on a desktop against
 * tread's simulator (robot_io_sim.cpp), where CI tests it.
 *
 * On a PROS robot (PROS 4 API; drive motors in pros::MotorGroup with encoder units set to
 * pros::v5::MotorUnits::degrees, an IMU in pros::Imu) the bodies are one line each:
 * @code
 * // 3.25 in wheels, 36:48 external gearing (motor turns 4/3 per wheel turn); use your figures.
 * constexpr double kMetersPerMotorDegree = 3.14159265358979 * 3.25 * 0.0254 / 360.0 / (4.0 / 3.0);
 * pros::MotorGroup left_drive({1, -2, 3}, pros::v5::MotorGears::blue, pros::v5::MotorUnits::degrees);
 * pros::MotorGroup right_drive({-4, 5, -6}, pros::v5::MotorGears::blue, pros::v5::MotorUnits::degrees);
 * pros::Imu imu(7);
 *
 * // pros::Motor::get_position: degrees of the motor shaft since the last tare (PROS_ERR_F, which
 * // is infinity, on an error: tread rejects the non-finite reading and holds its estimate).
 * double robot_io::left_distance() noexcept { return left_drive.get_position() * kMetersPerMotorDegree; }
 * double robot_io::right_distance() noexcept { return right_drive.get_position() * kMetersPerMotorDegree; }
 * // pros::Imu::get_rotation: degrees, unbounded, CLOCKWISE positive; tread wants CCW radians.
 * double robot_io::heading() noexcept { return -imu.get_rotation() * 3.14159265358979 / 180.0; }
 * // pros::Motor::move_voltage: millivolts in [-12000, 12000].
 * void robot_io::set_drive_voltages(double left, double right) noexcept {
 *   left_drive.move_voltage(static_cast<std::int32_t>(left * 1000.0));
 *   right_drive.move_voltage(static_cast<std::int32_t>(right * 1000.0));
 * }
 * // pros::Task::delay_until(&last, 10): sleeps until last + 10 ms and advances last, so the
 * // period holds however long the tick's work took (pros::delay(10) would drift).
 * void robot_io::wait_next_tick() noexcept {
 *   static std::uint32_t last = pros::millis();
 *   pros::Task::delay_until(&last, 10);
 * }
 * @endcode
 * Calibrate the IMU (imu.reset(true)) in initialize(), not in autonomous().
 */

namespace robot_io {

/** Left drive wheel travel since the program started, meters, forward positive. */
double left_distance() noexcept;

/** Right drive wheel travel since the program started, meters, forward positive. */
double right_distance() noexcept;

/** Robot heading from the IMU, radians, counter-clockwise positive, any range (not wrapped). */
double heading() noexcept;

/** Commands both sides of the drive, volts in [-12, 12] (positive drives forward). */
void set_drive_voltages(double left, double right) noexcept;

/** Returns at the start of the next 10 ms period (a fixed-rate wait that does not drift). */
void wait_next_tick() noexcept;

}  // namespace robot_io
