// 03_pid: a flywheel velocity loop, PIDF on top of a motor feedforward, with anti-windup and
// exit conditions, on a simulated flywheel written here. Twin of 03_pid.py.
#include <algorithm>
#include <cstdio>

#include "tread/control/exit_conditions.hpp"
#include "tread/control/feedforward.hpp"
#include "tread/control/pid.hpp"

namespace {

// The real flywheel: V = ks sign(w) + kv w + ka dw/dt (w in rad/s). Its figures are what the
// controller does not know exactly.
struct Flywheel {
  double ks = 0.3, kv = 0.03, ka = 0.01;  // V, V/(rad/s), V/(rad/s^2)
  double speed = 0.0;                     // rad/s
  void step(double volts, double dt) {
    for (int i = 0; i < 10; ++i) {  // 10 Euler steps per controller tick
      const double friction = speed > 0.0 ? ks : std::clamp(volts, -ks, ks);
      speed += (volts - friction - kv * speed) / ka * (dt / 10.0);
    }
  }
};

const char* name(tread::ExitReason reason) {
  switch (reason) {
    case tread::ExitReason::error_within_tolerance: return "error_within_tolerance";
    case tread::ExitReason::speed_below_threshold: return "speed_below_threshold";
    case tread::ExitReason::timeout: return "timeout";
    case tread::ExitReason::fault: return "fault";
    case tread::ExitReason::none: break;
  }
  return "none";
}

void spin_up(tread::AntiWindup anti_windup, const char* label) {
  const double dt = 0.01;         // s, the 10 ms loop of a VEX V5 or FRC robot
  const double setpoint = 300.0;  // rad/s
  // The characterized model is a little off (ks 0.3, kv 0.03, ka 0.01 really); the PID fixes the rest.
  const tread::MotorFeedforward feedforward{0.25, 0.028, 0.009};
  tread::Pid pid({.kp = 0.1, .ki = 0.5},
                 {.output_min = -12.0, .output_max = 12.0, .anti_windup = anti_windup});
  // Done when within 3 rad/s for 0.2 s; stuck when the speed changes less than 5 rad/s^2 for
  // 0.5 s; give up after 3 s.
  tread::ExitConditions exit_conditions{tread::ErrorExit{3.0, 0.2}, tread::SpeedExit{5.0, 0.5},
                                        tread::TimeoutExit{3.0}};
  Flywheel flywheel;
  double peak = 0.0, settled_at = 0.0;
  for (int tick = 1; tick <= 300; ++tick) {
    const double before = flywheel.speed;
    const double volts =
        pid.update(setpoint, flywheel.speed, dt, {.feedforward = feedforward.calculate(setpoint)});
    flywheel.step(volts, dt);
    peak = std::max(peak, flywheel.speed);
    const double acceleration = (flywheel.speed - before) / dt;
    if (!exit_conditions.done()) {  // the reason latches: stop asking once it is set
      exit_conditions.update(setpoint - flywheel.speed, acceleration, dt);
      settled_at = tick * dt;
    }
  }
  std::printf("%-17s %s at %.2f s, overshoot %5.1f rad/s, error after 3 s %+.3f rad/s, integral %.3f V\n",
              label, name(exit_conditions.reason()), settled_at, peak - setpoint, setpoint - flywheel.speed,
              pid.terms().i);
}

}  // namespace

int main() {
  const tread::MotorFeedforward feedforward{0.25, 0.028, 0.009};
  std::printf("flywheel to 300 rad/s: feedforward %.2f V, the real flywheel needs %.2f V\n",
              feedforward.calculate(300.0), 0.3 + 0.03 * 300.0);
  // kp = 0.1 V per rad/s asks for 30 V at the start: the output saturates at 12 V while the
  // flywheel spins up, and without anti-windup the integral piles up and overshoots.
  spin_up(tread::AntiWindup::none, "no anti-windup:");
  spin_up(tread::AntiWindup::clamping, "clamping:");
  spin_up(tread::AntiWindup::back_calculation, "back-calculation:");
  return 0;
}
