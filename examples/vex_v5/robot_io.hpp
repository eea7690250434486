#pragma once
/**
 * @file
 * The robot's hardware and its RTOS as autonomous.cpp sees them: a few functions in SI units.
 * Implement them once for your robot; the routine uses nothing else, so it also runs on a
 * desktop against tread's simulator (robot_io_sim.cpp), where CI tests it.
 *
 * On a PROS robot (PROS 4 API; drive motors in pros::MotorGroup with encoder units set to
 * pros::v5::MotorUnits::degrees, an IMU in pros::Imu, an intake motor) the bodies are:
 * @code
 * // 3.25 in wheels, 36:48 external gearing (motor turns 4/3 per wheel turn); use your figures.
 * constexpr double kMetersPerMotorDegree = 3.14159265358979 * 3.25 * 0.0254 / 360.0 / (4.0 / 3.0);
 * constexpr double kMetersPerSecondPerRpm = kMetersPerMotorDegree * 360.0 / 60.0;
 * pros::MotorGroup left_drive({1, -2, 3}, pros::v5::MotorGears::blue, pros::v5::MotorUnits::degrees);
 * pros::MotorGroup right_drive({-4, 5, -6}, pros::v5::MotorGears::blue, pros::v5::MotorUnits::degrees);
 * pros::Motor intake_motor(8, pros::v5::MotorGears::blue);
 * pros::Imu imu(7);
 * pros::Mutex chassis_mutex;
 *
 * // pros::Motor::get_position: degrees of the motor shaft since the last tare (PROS_ERR_F, which
 * // is infinity, on an error: tread rejects the non-finite reading and holds its estimate).
 * double robot_io::left_distance() noexcept { return left_drive.get_position() * kMetersPerMotorDegree; }
 * double robot_io::right_distance() noexcept { return right_drive.get_position() * kMetersPerMotorDegree; }
 * // pros::Motor::get_actual_velocity: motor rpm (an implausible one is rejected for the encoders').
 * double robot_io::left_velocity() noexcept { return left_drive.get_actual_velocity() * kMetersPerSecondPerRpm; }
 * double robot_io::right_velocity() noexcept { return right_drive.get_actual_velocity() * kMetersPerSecondPerRpm; }
 * // pros::Imu::get_rotation: degrees, unbounded, CLOCKWISE positive; tread wants CCW radians.
 * double robot_io::heading() noexcept { return -imu.get_rotation() * 3.14159265358979 / 180.0; }
 * // pros::Motor::move_voltage: millivolts in [-12000, 12000].
 * void robot_io::set_drive_voltages(double left, double right) noexcept {
 *   left_drive.move_voltage(static_cast<std::int32_t>(left * 1000.0));
 *   right_drive.move_voltage(static_cast<std::int32_t>(right * 1000.0));
 * }
 * void robot_io::set_intake_voltage(double volts) noexcept {
 *   intake_motor.move_voltage(static_cast<std::int32_t>(volts * 1000.0));
 * }
 * // The chassis task: a pros::Task one priority above autonomous(), running period every 10 ms.
 * // pros::Task::delay_until(&last, 10) sleeps until last + 10 ms and advances last, so the period
 * // holds however long the tick took (pros::delay(10) would drift).
 * void robot_io::start_chassis_task(void (*period)() noexcept) noexcept {
 *   static pros::Task task([period] {
 *     std::uint32_t last = pros::millis();
 *     while (true) {
 *       period();
 *       pros::Task::delay_until(&last, 10);
 *     }
 *   }, TASK_PRIORITY_DEFAULT + 1, TASK_STACK_DEPTH_DEFAULT, "chassis");
 * }
 * void robot_io::lock_chassis() noexcept { chassis_mutex.take(TIMEOUT_MAX); }
 * void robot_io::unlock_chassis() noexcept { chassis_mutex.give(); }
 * // The autonomous task's sleep: pros::delay takes milliseconds.
 * void robot_io::sleep(double seconds) noexcept { pros::delay(static_cast<std::uint32_t>(seconds * 1000.0 + 0.5)); }
 * @endcode
 * Calibrate the IMU (imu.reset(true)) in initialize(), not in autonomous().
 */

namespace robot_io {

/** Left drive wheel travel since the program started, meters, forward positive. */
double left_distance() noexcept;

/** Right drive wheel travel since the program started, meters, forward positive. */
double right_distance() noexcept;

/** Left drive wheel speed from the smart motors, m/s, forward positive. */
double left_velocity() noexcept;

/** Right drive wheel speed from the smart motors, m/s. */
double right_velocity() noexcept;

/** Robot heading from the IMU, radians, counter-clockwise positive, any range (not wrapped). */
double heading() noexcept;

/** Commands both sides of the drive, volts in [-12, 12] (positive drives forward). */
void set_drive_voltages(double left, double right) noexcept;

/** Commands the intake roller, volts in [-12, 12] (positive takes a game piece in, 0 stops it). */
void set_intake_voltage(double volts) noexcept;

/**
 * Starts the chassis task: period() is called every 10 ms (a fixed rate that does not drift),
 * in a task of higher priority than autonomous(). Called once.
 */
void start_chassis_task(void (*period)() noexcept) noexcept;

/** Takes the mutex that guards the chassis between the chassis task and autonomous(). */
void lock_chassis() noexcept;

/** Gives it back. */
void unlock_chassis() noexcept;

/** Sleeps the calling (autonomous) task for seconds (a multiple of the 10 ms period). */
void sleep(double seconds) noexcept;

}  // namespace robot_io
