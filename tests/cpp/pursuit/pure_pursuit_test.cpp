// PurePursuit: configuration, steering laws, limits, end of path, reverse driving and faults,
// on exact (unicycle) and lagged robots.
#include "tread/pursuit/pure_pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "pursuit_test_support.hpp"
#include "tread/geometry/angle.hpp"

using tread::Constraints;
using tread::ExitReason;
using tread::Path;
using tread::Pose2;
using tread::PurePursuit;
using tread::PurePursuitConfig;
using tread::PursuitFault;
using tread::PursuitOutput;
using tread::PursuitState;
using tread::SteeringLaw;
using tread::Trajectory;
using tread::pursuit_test::message_of;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
constexpr double kDt = 0.01;

const Constraints kLimits{.max_velocity = 2.0, .max_acceleration = 2.0,
                          .max_centripetal_acceleration = 2.0, .track_width = 0.5,
                          .max_wheel_speed = 2.0};

Path s_curve() { return Path::quintic({{0, 0, 0}, {3, 2, 0}}); }

PurePursuitConfig config() { return {.track_width = 0.5}; }

// A robot that does exactly what it is told: the unicycle moved along the commanded arc.
Pose2 drive(const Pose2& pose, const PursuitOutput& out, double dt) {
  return pose.exp({out.v * dt, 0.0, out.omega * dt});
}

// A robot whose wheels follow their targets through a first-order lag.
struct LaggedRobot {
  Pose2 pose;
  double tau = 0.05;
  double track_width = 0.5;
  double left = 0.0, right = 0.0;
  void step(const PursuitOutput& out, double dt) {
    const double a = 1.0 - std::exp(-dt / tau);
    left += (out.left_velocity - left) * a;
    right += (out.right_velocity - right) * a;
    pose = pose.exp({(left + right) / 2 * dt, 0.0, (right - left) / track_width * dt});
  }
};

struct RunResult {
  std::vector<PursuitOutput> ticks;
  Pose2 final_pose;
};

// Runs pursuit on an exact robot from start until done (or max_ticks).
RunResult run(PurePursuit& pursuit, Pose2 start, int max_ticks = 3000) {
  RunResult r;
  Pose2 pose = start;
  for (int k = 0; k < max_ticks && !pursuit.done(); ++k) {
    r.ticks.push_back(pursuit.update(pose, kDt));
    pose = drive(pose, r.ticks.back(), kDt);
  }
  r.final_pose = pose;
  return r;
}

}  // namespace

TEST(PurePursuitConfig, RejectsBadFieldsWithTheirNames) {
  const auto bad = [](auto change) {
    PurePursuitConfig c = config();
    change(c);
    return message_of([&] { c.validate(); });
  };
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.track_width = 0.0; }),
            "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.lookahead.distance = kNan; }),
            "lookahead.distance must be finite and in [1e-06, 1e+06], got nan");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.time_lead = -0.01; }),
            "time_lead must be finite and in [0, 1e+06], got -0.01");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.search_window = kInf; }),
            "search_window must be finite and in [1e-06, 1e+06], got inf");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.recovery_distance = 0.0; }),
            "recovery_distance must be in [1e-06, 1e+06] or inf (never search the recovery window), got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.recovery_window = -1.0; }),
            "recovery_window must be finite and in [1e-06, 1e+06], got -1");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_deviation = kNan; }),
            "max_deviation must be in [1e-06, 1e+06] or inf (never), got nan");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_rejected_ticks = 0; }),
            "max_rejected_ticks must be >= 1, got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_wheel_speed = -1.0; }),
            "max_wheel_speed must be in [1e-06, 1e+06] or inf (no limit), got -1");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_angular_velocity = 0.0; }),
            "max_angular_velocity must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_lateral_acceleration = kNan; }),
            "max_lateral_acceleration must be in [1e-06, 1e+06] or inf (no limit), got nan");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.max_velocity_rate = 0.0; }),
            "max_velocity_rate must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.position_tolerance = 0.0; }),
            "position_tolerance must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.lateral_tolerance = kInf; }),
            "lateral_tolerance must be finite and in [1e-06, 1e+06], got inf");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.settle_gain = -2.0; }),
            "settle_gain must be finite and in [1e-06, 1e+06], got -2");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.settle_time = kNan; }),
            "settle_time must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.settle_timeout = 0.0; }),
            "settle_timeout must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(bad([](PurePursuitConfig& c) { c.heading_gain = 0.0; }),
            "heading_gain must be finite and in [1e-06, 1e+06], got 0");
  PurePursuitConfig prefixed = config();
  prefixed.track_width = -1.0;
  EXPECT_EQ(message_of([&] { prefixed.validate("pursuit."); }),
            "pursuit.track_width must be finite and in [0.01, 10], got -1");
  EXPECT_EQ(bad([](PurePursuitConfig&) {}), "no exception");
}

TEST(PurePursuit, ConstructorValidatesTheConfigAndTheTrajectory) {
  const Path path = s_curve();
  EXPECT_EQ(message_of([&] { PurePursuit(path, kLimits, PurePursuitConfig{}); }),
            "track_width must be finite and in [0.01, 10], got 0");
  const Path other = Path::quintic({{0, 0, 0}, {2, 0, 0}});
  const Trajectory wrong = Trajectory::generate(other, kLimits);
  const std::string message = message_of([&] { PurePursuit(path, wrong, config()); });
  EXPECT_EQ(message.rfind("trajectory.length() must be equal to path.length() (", 0), 0u) << message;
  const Path reversed = s_curve().with_reversed(true);
  const Trajectory forward = Trajectory::generate(s_curve(), kLimits);
  EXPECT_EQ(message_of([&] { PurePursuit(reversed, forward, config()); }),
            "trajectory must drive the reversed path backwards (generate it from this path)");
}

TEST(PurePursuit, OnThePathItCommandsThePlan) {
  // Feedforward steering on an exact robot: the commands are the trajectory's (sampled dt/2
  // ahead) and the robot stays on the path.
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const RunResult r = run(pursuit, plan.start_state().pose);
  ASSERT_TRUE(pursuit.done());
  for (const PursuitOutput& out : r.ticks) {
    if (out.state != PursuitState::following) continue;
    const tread::TrajectoryState ref = plan.sample(out.time + kDt / 2);
    ASSERT_NEAR(out.v, ref.velocity, 0.02) << out.time;
    ASSERT_LT(std::abs(out.cross_track_error), 5e-4) << out.time;
  }
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(tread::distance(r.final_pose.translation(), pursuit.goal().translation()), 0.006);
  EXPECT_NEAR(r.ticks.back().time, plan.duration(), 0.15);
}

TEST(PurePursuit, OnACircleBothLawsCommandItsCurvature) {
  const Path path = tread::pursuit_test::arc(1.5, tread::kPi, 3000);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  for (const SteeringLaw law : {SteeringLaw::pure, SteeringLaw::feedforward}) {
    PurePursuitConfig c = config();
    c.steering = law;
    // The robot is put 2.4 m along at once: a quarter circle is nearly straight (1.11 times its
    // chord, eq. 8), so the progress may move there, if the recovery window reaches it.
    c.recovery_window = 3.0;
    PurePursuit pursuit(path, plan, c);
    pursuit.update({0.0, 0.0, 0.0}, kDt);
    // A robot on the circle, tangent to it, a quarter of the way round.
    const Pose2 on_circle{1.5, 1.5, tread::kPi / 2};
    const PursuitOutput out = pursuit.update(on_circle, kDt);
    EXPECT_NEAR(out.curvature, 1.0 / 1.5, 2e-3) << static_cast<int>(law);
    EXPECT_NEAR(out.omega, out.v / 1.5, 2e-3 * std::abs(out.v) + 1e-9);
  }
}

TEST(PurePursuit, SteersBackTowardThePathWithPursuitGains) {
  // 2 cm left of a straight path, heading along it: the correction turns right with the
  // curvature of the arc through the lookahead point, about -2 e / L² (eq. 3).
  const Path path = tread::pursuit_test::straight(10.0, 2001);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const PursuitOutput out = pursuit.update({0.5, 0.02, 0.0}, kDt);
  const double l = out.lookahead_distance;
  EXPECT_LT(out.curvature, 0.0);
  EXPECT_NEAR(out.curvature, -2.0 * 0.02 / (l * l), 0.02 * 2.0 * 0.02 / (l * l));
  EXPECT_NEAR(out.cross_track_error, 0.02, 1e-12);
}

TEST(PurePursuit, ConvergesFromAnOffsetStartOnALaggedRobot) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.time_lead = 0.05;  // the lag below
  PurePursuit pursuit(path, plan, c);
  LaggedRobot robot{.pose = {-0.03, 0.06, 0.05}};
  double worst_late = 0.0;
  int ticks = 0;
  while (!pursuit.done() && ticks < 2000) {
    const PursuitOutput out = pursuit.update(robot.pose, kDt);
    robot.step(out, kDt);
    if (out.time > 1.0) worst_late = std::max(worst_late, std::abs(out.cross_track_error));
    ++ticks;
  }
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(worst_late, 0.005);
  EXPECT_LT(tread::distance(robot.pose.translation(), pursuit.goal().translation()), 0.01);
}

TEST(PurePursuit, SlowsForCornersInsteadOfCuttingThem) {
  const Path path = tread::pursuit_test::arc(1.0, tread::kPi, 2000);
  const Trajectory plan = Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 2.0});
  PurePursuitConfig c = config();
  c.max_angular_velocity = 0.8;
  c.max_lateral_acceleration = 1.0;
  c.settle_timeout = 5.0;  // the limits make the robot slower than the plan
  PurePursuit limited(path, plan, c);
  const RunResult r = run(limited, plan.start_state().pose);
  bool was_limited = false;
  double fastest = 0.0;
  for (const PursuitOutput& out : r.ticks) {
    ASSERT_LE(std::abs(out.omega), 0.8 + 1e-9);
    ASSERT_LE(out.v * out.v * std::abs(out.curvature), 1.0 + 1e-9);
    // Not cut: the robot stays on the arc.
    ASSERT_LT(std::abs(out.cross_track_error), 4e-3) << out.time;
    was_limited = was_limited || out.limited;
    fastest = std::max(fastest, out.v);
  }
  EXPECT_TRUE(was_limited);
  EXPECT_LT(fastest, 0.8 * 1.0 + 0.05);  // ω = v / R <= 0.8 rad/s on the 1 m arc
  EXPECT_GT(plan.sample(plan.duration() / 2).velocity, 1.4);  // the plan was faster
  EXPECT_EQ(limited.exit_reason(), ExitReason::error_within_tolerance);
}

TEST(PurePursuit, LimitsWheelSpeedsAndTheRateOfTheSpeedCommand) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, {.max_velocity = 3.0, .max_acceleration = 4.0});
  PurePursuitConfig c = config();
  c.max_wheel_speed = 1.2;
  c.max_velocity_rate = 1.5;  // slower than the plan's 4 m/s²: the robot falls behind it
  c.settle_timeout = 5.0;
  PurePursuit pursuit(path, plan, c);
  const RunResult r = run(pursuit, plan.start_state().pose);
  double previous = 0.0;
  for (const PursuitOutput& out : r.ticks) {
    ASSERT_LE(std::abs(out.left_velocity), 1.2 + 1e-9);
    ASSERT_LE(std::abs(out.right_velocity), 1.2 + 1e-9);
    if (!out.done) {
      ASSERT_LE(std::abs(out.v - previous), 1.5 * kDt + 1e-9) << out.time;
    } else {
      // Done stops at once, from at most the settle law's speed at the tolerance's edge.
      ASSERT_LE(std::abs(previous), c.settle_gain * c.position_tolerance + 1e-12);
    }
    previous = out.v;
  }
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
}

TEST(PurePursuit, WheelTargetsFollowTheKinematics) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const RunResult r = run(pursuit, plan.start_state().pose);
  for (const PursuitOutput& out : r.ticks) {
    ASSERT_NEAR(out.left_velocity, out.v - out.omega * 0.25, 1e-12);
    ASSERT_NEAR(out.right_velocity, out.v + out.omega * 0.25, 1e-12);
    ASSERT_NEAR(out.left_acceleration, out.acceleration - out.angular_acceleration * 0.25, 1e-12);
    ASSERT_NEAR(out.right_acceleration, out.acceleration + out.angular_acceleration * 0.25, 1e-12);
  }
}

TEST(PurePursuit, EndsDeliberatelyAndReportsWhy) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const RunResult r = run(pursuit, plan.start_state().pose);
  // following -> settling -> done, never back.
  int phase = 0;
  bool extension_seen = false;
  for (const PursuitOutput& out : r.ticks) {
    const int now = static_cast<int>(out.state);
    ASSERT_GE(now, phase);
    phase = now;
    extension_seen = extension_seen || out.lookahead_source == tread::LookaheadSource::extension;
  }
  EXPECT_TRUE(extension_seen);
  const PursuitOutput& last = r.ticks.back();
  EXPECT_EQ(last.state, PursuitState::done);
  EXPECT_TRUE(last.done);
  EXPECT_EQ(last.exit_reason, ExitReason::error_within_tolerance);
  EXPECT_EQ(last.fault, PursuitFault::none);
  EXPECT_EQ(last.v, 0.0);
  EXPECT_EQ(last.omega, 0.0);
  EXPECT_EQ(last.left_velocity, 0.0);
  EXPECT_EQ(last.right_velocity, 0.0);
  // Done is sticky: later ticks change nothing.
  const PursuitOutput again = pursuit.update(r.final_pose, kDt);
  EXPECT_TRUE(again.done);
  EXPECT_EQ(again.v, 0.0);
}

TEST(PurePursuit, SettlesWithoutOscillating) {
  // A lagged robot overshoots the end of the plan slightly; the settle law brings it back once.
  const Path path = tread::pursuit_test::straight(3.0, 601);
  const Trajectory plan = Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 3.0});
  PurePursuit pursuit(path, plan, config());
  LaggedRobot robot{.pose = plan.start_state().pose, .tau = 0.04};
  std::vector<double> settle_speeds;
  for (int k = 0; k < 1000 && !pursuit.done(); ++k) {
    const PursuitOutput out = pursuit.update(robot.pose, kDt);
    robot.step(out, kDt);
    if (out.state == PursuitState::settling) settle_speeds.push_back(out.v);
  }
  ASSERT_TRUE(pursuit.done());
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  int sign_changes = 0;
  for (std::size_t i = 1; i < settle_speeds.size(); ++i) {
    if (settle_speeds[i] * settle_speeds[i - 1] < 0.0) ++sign_changes;
  }
  EXPECT_LE(sign_changes, 1);
  EXPECT_LT(std::abs(robot.pose.x - 3.0), 0.008);
}

TEST(PurePursuit, SettlesTheHeadingWhenAsked) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.settle_heading = true;
  PurePursuit pursuit(path, plan, c);
  // The robot drives the plan but its heading drifts by 0.1 rad near the end (a bump).
  Pose2 pose = plan.start_state().pose;
  bool bumped = false;
  bool turned_in_place = false;
  for (int k = 0; k < 3000 && !pursuit.done(); ++k) {
    const PursuitOutput out = pursuit.update(pose, kDt);
    if (out.state == PursuitState::settling && !bumped) {
      pose = Pose2::make(pose.x, pose.y, pose.heading + 0.1);
      bumped = true;
    }
    if (out.state == PursuitState::settling && out.v == 0.0 && out.omega != 0.0) turned_in_place = true;
    pose = drive(pose, out, kDt);
  }
  ASSERT_TRUE(pursuit.done());
  EXPECT_TRUE(turned_in_place);
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(std::abs(tread::angle_difference(pose.heading, pursuit.goal().heading)), 0.011);
}

TEST(PurePursuit, DrivesAReversedPathBackwards) {
  const Path path = Path::quintic({{0, 0, 0}, {2, 1, 0}}, {.reversed = true});
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const Pose2 start = plan.start_state().pose;
  EXPECT_NEAR(std::abs(start.heading), tread::kPi, 1e-9);  // the robot faces backwards
  const RunResult r = run(pursuit, Pose2::make(start.x, start.y + 0.02, start.heading));
  ASSERT_TRUE(pursuit.done());
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  double slowest = 0.0;
  for (const PursuitOutput& out : r.ticks) {
    if (out.state == PursuitState::following) slowest = std::max(slowest, out.v);
    if (out.time > 1.0 && out.state == PursuitState::following) {
      ASSERT_LT(std::abs(out.cross_track_error), 3e-3) << out.time;
    }
  }
  EXPECT_LE(slowest, 1e-12);  // never forward while following
  EXPECT_LT(tread::distance(r.final_pose.translation(), pursuit.goal().translation()), 0.006);
}

// Issue 12 (catch-up re-timing): this test used to expect the held robot to be 1 m behind its
// schedule and told to go faster than the plan's 2 m/s at t = 1 s, its top speed: exactly the
// defect (a hold on a 1.2 m/s plan measured 3.16 m/s commanded). Now the schedule is re-timed to
// at most 0.25 s behind the robot, and the temporal catch-up stays within the plan's speed.
TEST(PurePursuit, TemporalTimingReTimesAHeldRobotWithinThePlansSpeedAndSpatialTimingWaits) {
  const Path path = tread::pursuit_test::straight(10.0, 2001);
  const Trajectory plan = Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 2.0});
  PurePursuitConfig temporal = config();
  PurePursuitConfig spatial = config();
  spatial.timing = tread::PursuitTiming::spatial;
  PurePursuit a(path, plan, temporal);
  PurePursuit b(path, plan, spatial);
  // A robot held at the start for 1 s.
  PursuitOutput out_a, out_b;
  double fastest = 0.0;
  for (int k = 0; k <= 100; ++k) {
    out_a = a.update({0.0, 0.0, 0.0}, kDt);
    out_b = b.update({0.0, 0.0, 0.0}, kDt);
    fastest = std::max(fastest, out_a.v);
  }
  EXPECT_NEAR(out_a.along_track_error, plan.sample(0.25).s, 1e-9);  // re-timed: 0.25 s of plan behind
  EXPECT_GT(out_a.v, out_b.v);                                      // still hurrying ...
  EXPECT_LE(fastest, 2.0);                                          // ... within the plan's speed
  EXPECT_LT(out_b.v, 0.05);  // spatial: still the plan's speed at the start
  EXPECT_NEAR(out_b.reference_time, kDt / 2, 1e-12);
}

TEST(PurePursuit, StopsWhenPushedBeyondTheMaximumDeviation) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.max_deviation = 0.5;
  PurePursuit pursuit(path, plan, c);
  Pose2 pose = plan.start_state().pose;
  for (int k = 0; k < 50; ++k) pose = drive(pose, pursuit.update(pose, kDt), kDt);
  const PursuitOutput out = pursuit.update({pose.x, pose.y - 0.8, pose.heading}, kDt);
  EXPECT_EQ(out.state, PursuitState::fault);
  EXPECT_EQ(out.fault, PursuitFault::off_path);
  EXPECT_TRUE(out.done);
  EXPECT_EQ(out.exit_reason, ExitReason::fault);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_EQ(out.omega, 0.0);
}

TEST(PurePursuit, RecoversWhenPushedWithinTheMaximumDeviation) {
  const Path path = tread::pursuit_test::straight(6.0, 1201);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  Pose2 pose = plan.start_state().pose;
  bool searched = false;
  for (int k = 0; k < 3000 && !pursuit.done(); ++k) {
    const PursuitOutput out = pursuit.update(pose, kDt);
    searched = searched || out.recovery_search;
    pose = drive(pose, out, kDt);
    if (k == 100) pose = Pose2::make(pose.x - 0.3, pose.y + 0.4, pose.heading);  // shoved
  }
  EXPECT_TRUE(searched);
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(tread::distance(pose.translation(), pursuit.goal().translation()), 0.01);
}

TEST(PurePursuit, RejectsBadInputAndHoldsTheLastCommand) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  Pose2 pose = plan.start_state().pose;
  PursuitOutput good;
  for (int k = 0; k < 60; ++k) {
    good = pursuit.update(pose, kDt);
    pose = drive(pose, good, kDt);
  }
  const PursuitOutput nan_pose = pursuit.update({kNan, pose.y, pose.heading}, kDt);
  EXPECT_TRUE(nan_pose.input_rejected);
  EXPECT_EQ(nan_pose.v, good.v);
  EXPECT_EQ(nan_pose.time, good.time);
  for (const double dt : {0.0, -0.01, kNan, kInf}) {
    const PursuitOutput bad_dt = pursuit.update(pose, dt);
    EXPECT_TRUE(bad_dt.input_rejected);
    EXPECT_EQ(bad_dt.omega, good.omega);
  }
  const PursuitOutput recovered = pursuit.update(pose, kDt);
  EXPECT_FALSE(recovered.input_rejected);
  EXPECT_NEAR(recovered.time, good.time + kDt, 1e-12);
}

TEST(PurePursuit, TooManyRejectedTicksInARowIsAFault) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.max_rejected_ticks = 5;
  PurePursuit pursuit(path, plan, c);
  pursuit.update(plan.start_state().pose, kDt);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(pursuit.update({kInf, 0.0, 0.0}, kDt).done);
  const PursuitOutput out = pursuit.update({kInf, 0.0, 0.0}, kDt);
  EXPECT_EQ(out.state, PursuitState::fault);
  EXPECT_EQ(out.fault, PursuitFault::invalid_input);
  EXPECT_EQ(out.v, 0.0);
}

TEST(PurePursuit, NeverCommandsNonFiniteValues) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const double specials[] = {kNan, kInf, -kInf, 1e300, 0.0};
  PurePursuitConfig c = config();
  c.max_deviation = kInf;
  PurePursuit pursuit(path, plan, c);
  for (int k = 0; k < 5000; ++k) {
    if (pursuit.done()) pursuit.reset();
    Pose2 pose{u(rng), u(rng), u(rng)};
    double dt = kDt;
    if (pick(rng) == 0) pose.x = specials[static_cast<std::size_t>(k) % 5];
    if (pick(rng) == 0) dt = specials[static_cast<std::size_t>(k + 1) % 5];
    const PursuitOutput out = pursuit.update(pose, dt);
    for (const double value : {out.v, out.omega, out.acceleration, out.angular_acceleration,
                               out.left_velocity, out.right_velocity, out.left_acceleration,
                               out.right_acceleration, out.curvature}) {
      ASSERT_TRUE(std::isfinite(value)) << k;
    }
  }
}

// Issue 12 (catch-up re-timing): a robot held back re-times the rest of its plan, so the timeout
// counts from the re-timed end, and the re-timing moves it back by at most the plan's duration.
// This test used to expect the timeout settle_timeout after the original plan's end; with that
// clock a robot shoved back times out before its re-timed plan ends (measured: six shove tests of
// recovery_test.cpp, PursuitRecovery.* and FollowerRecovery.*, time out).
TEST(PurePursuit, TimesOutWhenTheRobotNeverArrives) {
  const Path path = tread::pursuit_test::straight(2.0, 401);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.settle_timeout = 0.5;
  PurePursuit pursuit(path, plan, c);
  PursuitOutput out;
  int ticks = 0;
  while (!out.done && ticks < 1000) {
    out = pursuit.update({0.0, 0.0, 0.0}, kDt);  // stuck at the start
    ++ticks;
  }
  EXPECT_EQ(out.exit_reason, ExitReason::timeout);
  EXPECT_NEAR(out.time, 2.0 * plan.duration() + 0.5, 0.02);
}

TEST(PurePursuit, ARobotStoppedBesideTheGoalFinishesAsStopped) {
  const Path path = tread::pursuit_test::straight(2.0, 401);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuitConfig c = config();
  c.recovery_window = 2.5;  // the robot is put 2 m along a straight path at once
  PurePursuit pursuit(path, plan, c);
  PursuitOutput out;
  int ticks = 0;
  // Beside the goal, 3 cm to the left (beyond lateral_tolerance), not moving.
  const Pose2 beside{2.0, 0.03, 0.0};
  while (!out.done && ticks < 2000) {
    out = pursuit.update(ticks < 10 ? plan.start_state().pose : beside, kDt, 0.0);
    ++ticks;
  }
  EXPECT_EQ(out.exit_reason, ExitReason::speed_below_threshold);
}

TEST(PurePursuit, ClosestPointSearchCostDoesNotGrowWithPathLength) {
  // Paths of 100 to 100,000 samples at the same spacing: the segments searched per tick are the
  // same, and far fewer than the path has.
  std::vector<std::size_t> worst;
  for (const std::size_t n : {100u, 1000u, 10000u, 100000u}) {
    const Path path = tread::pursuit_test::straight(0.005 * static_cast<double>(n - 1), n);
    const Trajectory plan = Trajectory::generate(path, kLimits);
    PurePursuit pursuit(path, plan, config());
    Pose2 pose{0.0, 0.01, 0.0};
    std::size_t most = 0;
    for (int k = 0; k < 40; ++k) {
      const PursuitOutput out = pursuit.update(pose, kDt);
      ASSERT_FALSE(out.recovery_search);
      most = std::max(most, out.visited_segments);
      pose = drive(pose, out, kDt);
    }
    worst.push_back(most);
  }
  EXPECT_LE(worst[0], 99u);  // the whole 0.5 m path fits in the window
  for (std::size_t i = 1; i < worst.size(); ++i) {
    // 0.5 m of 5 mm segments: 100, or 101 when rounding puts one more start inside the window.
    EXPECT_GE(worst[i], 100u);
    EXPECT_LE(worst[i], 101u);
  }
}

TEST(PurePursuit, UpdateDoesNotAllocate) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  Pose2 pose = plan.start_state().pose;
  tread::testing::AllocationCounter counter;
  for (int k = 0; k < 600; ++k) pose = drive(pose, pursuit.update(pose, kDt), kDt);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(pursuit.done());
}

TEST(PurePursuit, ResetStartsTheMotionOver) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config());
  const RunResult first = run(pursuit, plan.start_state().pose);
  ASSERT_TRUE(pursuit.done());
  pursuit.reset();
  EXPECT_FALSE(pursuit.done());
  EXPECT_EQ(pursuit.state(), PursuitState::following);
  const RunResult second = run(pursuit, plan.start_state().pose);
  ASSERT_EQ(first.ticks.size(), second.ticks.size());
  EXPECT_EQ(first.final_pose, second.final_pose);
}

TEST(PathFromTrajectory, ReproducesThePathItWasPlannedOn) {
  for (const bool reversed : {false, true}) {
    const Path path = Path::quintic({{0, 0, 0}, {1.5, 1, tread::kPi / 2}, {0, 2, tread::kPi}},
                                    {.reversed = reversed});
    const Trajectory plan = Trajectory::generate(path, kLimits);
    const Path back = tread::path_from_trajectory(plan);
    EXPECT_EQ(back.reversed(), reversed);
    EXPECT_NEAR(back.length(), path.length(), 1e-9);
    for (double s = 0.0; s < path.length(); s += 0.037) {
      const tread::PathSample a = path.sample_at_distance(s);
      const tread::PathSample b = back.sample_at_distance(s);
      ASSERT_NEAR(a.x, b.x, 1e-4) << s;
      ASSERT_NEAR(a.y, b.y, 1e-4) << s;
      ASSERT_NEAR(tread::angle_difference(a.heading, b.heading), 0.0, 1e-3) << s;
      ASSERT_NEAR(a.curvature, b.curvature, 2e-2) << s;
    }
    // And it can be followed with the trajectory alone.
    PurePursuit pursuit(plan, config());
    const RunResult r = run(pursuit, plan.start_state().pose);
    EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance) << reversed;
  }
  EXPECT_EQ(message_of([] {
              tread::path_from_trajectory(Trajectory::generate(s_curve(), kLimits), 0.0);
            }),
            "spacing must be finite and > 0, got 0");
}
