#include "tread/trajectory/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "allocation_counter.hpp"
#include "trajectory_test_support.hpp"

using tread::Constraints;
using tread::Path;
using tread::Trajectory;
using tread::TrajectoryState;
using tread::VelocityZone;
using namespace tread::testing;

namespace {

Constraints basic(double v = 3.0, double a = 2.5) {
  Constraints c;
  c.max_velocity = v;
  c.max_acceleration = a;
  return c;
}

}  // namespace

TEST(Trajectory, StraightLineTakesTheTrapezoidTime) {
  const Path path = make_path({line_piece(5.0)});
  const Trajectory trajectory = Trajectory::generate(path, basic(3.0, 2.5));
  // Accelerate 1.2 s over 1.8 m, cruise 1.4 m at 3 m/s, brake 1.2 s.
  EXPECT_NEAR(trajectory.duration(), 2.4 + 1.4 / 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(trajectory.length(), 5.0);
  EXPECT_DOUBLE_EQ(trajectory.jerk_free_duration(), trajectory.duration());
  const TrajectoryState mid = trajectory.sample(trajectory.duration() / 2);
  EXPECT_NEAR(mid.velocity, 3.0, 1e-9);
  EXPECT_NEAR(mid.s, 2.5, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.6).velocity, 1.5, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.6).s, 0.5 * 2.5 * 0.36, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.6).acceleration, 2.5, 1e-12);
}

TEST(Trajectory, GridIsOnlyAsFineAsTheBindingLimitsNeed) {
  // A straight line sampled every 10 cm: nothing bends, so the pieces are the path's segments
  // (plus the two kinks of the trapezoid), and the time is still the exact trapezoid's.
  const Path line = Path::quintic({{0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}});
  const Trajectory straight = Trajectory::generate(line, basic(3.0, 2.5));
  EXPECT_LE(straight.size(), line.size() + 2);
  EXPECT_NEAR(straight.duration(), 2.4 + 1.4 / 3.0, 1e-9);
  // A slalom: with no limit that depends on the curvature the grid is the path's samples (plus
  // a node at each of its 3 zeros of curvature, and the trapezoid's kinks); a binding
  // centripetal limit divides the bends (eq. 14a), and the exact limit still holds.
  const Path slalom = Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.5, 0.0}, {2.0, -0.5, 0.0}, {3.0, 0.0, 0.0}});
  const Trajectory free = Trajectory::generate(slalom, basic(3.0, 2.5));
  EXPECT_LE(free.size(), slalom.size() + 5);
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  const Trajectory bound = Trajectory::generate(slalom, c);
  EXPECT_GT(bound.size(), slalom.size() + 10);
  const Violations v = check(bound, slalom, c, 1e-3);
  EXPECT_LT(v.centripetal, 1e-9);
  EXPECT_LT(v.geometry, 1e-9);
}

TEST(Trajectory, WheelAccelerationHoldsAtAZeroOfTheCurvatureNextToANode) {
  // Curvature linear through zero 1.4e-9 m before a grid node (0.05 m): the zero's node is placed
  // to the last bit and the curvature it was moved by is kept in both segments' margins, so the
  // chord slope over the 1e-9 m segment cannot break the wheel rows (eq. 12a).
  tread::PathSamples samples;
  samples.s = {0.0, 0.1};
  samples.x = {0.0, 0.1};
  samples.y = {0.0, 0.0};
  samples.curvature = {-50.0 + 1.42e-6, 50.0 + 1.42e-6};
  samples.dcurvature = {1000.0, 1000.0};
  samples.heading = {0.0, 0.1 * (samples.curvature[0] + samples.curvature[1]) / 2.0};
  const Path path = Path::from_samples(samples);
  Constraints c = basic(1.0, 2.0);
  c.track_width = 0.3;
  c.max_wheel_acceleration = 2.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_TRUE(std::isfinite(trajectory.duration()));
  const double zero = 0.05 - 1.42e-9;
  double worst = 0.0;
  for (int i = -1000; i <= 1000; ++i) {
    const TrajectoryState st = trajectory.sample(trajectory.time_at_distance(zero + i * 1e-10));
    worst = std::max({worst, std::abs(st.left_acceleration), std::abs(st.right_acceleration)});
  }
  EXPECT_LE(worst, 2.0 * (1.0 + 1e-6));
  EXPECT_LT(check(trajectory, path, c, 1e-3).wheel_acceleration, 1e-6);
}

TEST(Trajectory, StalledBezierEndsGiveFiniteTrajectoriesWithinTheLimits) {
  // Control points on their anchors (curvature ~ s^(-1/2) at the stalled ends), planned with a
  // wheel acceleration limit: a finite duration within every limit (was infinite or NaN).
  for (const auto& points : {std::vector<tread::Vec2>{{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}, {2.0, 0.0}},
                             std::vector<tread::Vec2>{{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}}}) {
    const Path path = Path::bezier(points);
    Constraints c = basic(2.0, 3.0);
    c.track_width = 0.3;
    c.max_wheel_acceleration = 5.0;
    const Trajectory trajectory = Trajectory::generate(path, c);
    EXPECT_GT(trajectory.duration(), 1.0);
    EXPECT_LT(trajectory.duration(), 5.0);
    const Violations v = check(trajectory, path, c, 1e-3);
    EXPECT_LT(v.velocity, 1e-9);
    EXPECT_LT(v.wheel_acceleration, 1e-6);
  }
}

TEST(Trajectory, CoupledWheelRowsNeverStallAtAnInteriorNode) {
  // A found-by-fuzzing path where a fast curvature change couples the wheel rows: the greedy
  // forward pass reached a node at zero speed and the duration was infinite (eq. 13b).
  tread::PathSamples samples;
  samples.s = {0.0, 0.045102, 0.045622, 0.046162};
  samples.x = samples.s;
  samples.y = {0.0, 0.0, 0.0, 0.0};
  samples.heading = {0.0, 0.0, 0.0, 0.0};
  samples.curvature = {-0.495, 1.135, 4.131, 1.067};
  samples.dcurvature = {0.0, 0.0, 0.0, 0.0};
  Constraints c = basic(2.95, 1.2);
  c.max_deceleration = 3.0;
  c.track_width = 0.186;
  c.max_wheel_acceleration = 7.1;
  const Path path = Path::from_samples(samples);
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_GT(trajectory.duration(), 0.2);
  EXPECT_LT(trajectory.duration(), 1.0);
  EXPECT_LT(check(trajectory, path, c, 1e-4).wheel_acceleration, 1e-6);
  // A rest-to-rest move on a one-segment path of 3 mm, with a wheel limit (was infinite too).
  const Path tiny = Path::quintic({{0.0, 0.0, 0.0}, {0.003, 0.0, 0.0}});
  const Trajectory nudge = Trajectory::generate(tiny, c);
  EXPECT_TRUE(std::isfinite(nudge.duration()));
  EXPECT_LT(nudge.duration(), 0.2);
}

TEST(Trajectory, WildCurvatureDataKeepsTheGridBounded) {
  // dcurvature alternating +-1e6 over 10 cm segments: the grid divides each segment at most
  // kMaxPiecesPerSegment times (it was unbounded: 1e7 pieces, 1.5 GB), and the limits still hold.
  tread::PathSamples samples;
  for (int i = 0; i <= 10; ++i) {
    samples.s.push_back(0.1 * i);
    samples.x.push_back(0.1 * i);
    samples.y.push_back(0.0);
    samples.heading.push_back(0.2 * 0.1 * i);
    samples.curvature.push_back(2.0);
    samples.dcurvature.push_back(i % 2 == 0 ? 1e6 : -1e6);
  }
  const Path path = Path::from_samples(samples);
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_LE(trajectory.size(), 2u * 10u * 256u);  // nodes, plus the breakpoints of eq. 13a
  EXPECT_LT(check(trajectory, path, c, 1e-3).centripetal, 1e-9);
}

TEST(Trajectory, ShortLineMakesATriangleWithSeparateDeceleration) {
  const Path path = make_path({line_piece(2.0)});
  Constraints c = basic(3.0, 2.0);
  c.max_deceleration = 4.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  // Peak v with v²/(2·2) + v²/(2·4) = 2: v² = 16/3.
  const double peak = std::sqrt(16.0 / 3.0);
  EXPECT_NEAR(trajectory.duration(), peak / 2.0 + peak / 4.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(peak / 2.0).velocity, peak, 1e-9);
  EXPECT_DOUBLE_EQ(trajectory.sample(trajectory.duration() - 0.01).acceleration, -4.0);
}

TEST(Trajectory, CircleAtTheCentripetalLimitHoldsConstantSpeed) {
  const double radius = 2.0;
  const Path path = make_path({arc_piece(radius, tread::kPi)});
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  c.start_velocity = std::sqrt(2.0 * radius);
  c.end_velocity = c.start_velocity;
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_NEAR(trajectory.duration(), path.length() / std::sqrt(2.0 * radius), 1e-9);
  for (double t = 0.0; t < trajectory.duration(); t += 0.05) {
    const TrajectoryState st = trajectory.sample(t);
    EXPECT_NEAR(st.velocity, 2.0, 1e-9);
    EXPECT_NEAR(st.angular_velocity, 1.0, 1e-9);
    EXPECT_NEAR(st.acceleration, 0.0, 1e-9);
  }
}

TEST(Trajectory, CircleFromRestReachesTheLimitSpeedAndStops) {
  const double radius = 1.5;
  const Path path = make_path({arc_piece(radius, 2.0 * tread::kPi)});
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  const double cruise = std::sqrt(2.0 * radius);
  const double ramp = cruise / 2.5;
  EXPECT_NEAR(trajectory.duration(), 2.0 * ramp + (path.length() - cruise * ramp) / cruise, 1e-9);
  EXPECT_NEAR(trajectory.sample(trajectory.duration() / 2).velocity, cruise, 1e-9);
}

TEST(Trajectory, WheelSpeedLimitOnACircleSlowsTheCenter) {
  const double radius = 1.0;
  const Path path = make_path({arc_piece(-radius, tread::kPi)});
  Constraints c = basic(3.0, 2.5);
  c.track_width = 0.6;
  c.max_wheel_speed = 2.0;
  c.start_velocity = 2.0 / (1.0 + 0.3 / radius);
  c.end_velocity = c.start_velocity;
  const Trajectory trajectory = Trajectory::generate(path, c);
  const TrajectoryState st = trajectory.sample(0.3);
  EXPECT_NEAR(st.velocity, 2.0 / 1.3, 1e-9);
  // A right turn: the left wheel is the outer one and runs at the limit.
  EXPECT_NEAR(st.left_velocity, 2.0, 1e-9);
  EXPECT_NEAR(st.right_velocity, 2.0 / 1.3 * 0.7, 1e-9);
  EXPECT_NEAR(st.curvature, -1.0, 1e-12);
}

TEST(Trajectory, AngularVelocityLimitOnACircle) {
  const Path path = make_path({arc_piece(0.5, tread::kPi)});
  Constraints c = basic(3.0, 2.5);
  c.max_angular_velocity = 2.0;
  c.start_velocity = 1.0;
  c.end_velocity = 1.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_NEAR(trajectory.duration(), path.length(), 1e-9);
  EXPECT_NEAR(trajectory.sample(0.5).angular_velocity, 2.0, 1e-9);
}

TEST(Trajectory, VelocityZoneCapsTheSpeedInsideOnly) {
  const Path path = make_path({line_piece(10.0)});
  Constraints c = basic(3.0, 2.5);
  c.velocity_zones = {{.start_distance = 4.0, .end_distance = 6.0, .max_velocity = 1.0}};
  const Trajectory trajectory = Trajectory::generate(path, c);
  EXPECT_NEAR(trajectory.sample(trajectory.time_at_distance(4.0)).velocity, 1.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(trajectory.time_at_distance(5.0)).velocity, 1.0, 1e-9);
  // 3 m/s is reached at 1.8 m; braking from 3 to 1 takes (9 - 1) / 5 = 1.6 m, from 2.4 m on.
  EXPECT_NEAR(trajectory.sample(trajectory.time_at_distance(2.0)).velocity, 3.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(trajectory.time_at_distance(3.2)).velocity, std::sqrt(9.0 - 5.0 * 0.8), 1e-9);
  // Leaving the zone at 6 m it speeds up again at once.
  EXPECT_NEAR(trajectory.sample(trajectory.time_at_distance(6.3)).velocity, std::sqrt(1.0 + 5.0 * 0.3), 1e-9);
  EXPECT_NEAR(check(trajectory, path, c).zone, 0.0, 1e-12);
  EXPECT_NEAR(trajectory.duration(), reference_duration(path, c), 1e-3 * trajectory.duration());
}

TEST(Trajectory, ReversedFollowsWpilibSigns) {
  const Path path = make_path({arc_piece(2.0, tread::kPi / 2)});
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  c.track_width = 0.5;
  c.reversed = true;
  const Trajectory backwards = Trajectory::generate(path, c);
  const Trajectory forwards = Trajectory::generate(path, basic(3.0, 2.5));
  const TrajectoryState st = backwards.sample(1.0);
  const tread::PathSample p = path.sample_at_distance(st.s);
  EXPECT_LT(st.velocity, 0.0);
  EXPECT_NEAR(st.pose.heading, tread::wrap_angle(p.heading + tread::kPi), 1e-12);
  EXPECT_NEAR(st.curvature, -0.5, 1e-12);
  // The path turns left in the direction of travel, so the robot's heading increases.
  EXPECT_GT(st.angular_velocity, 0.0);
  EXPECT_NEAR(st.angular_velocity, st.velocity * st.curvature, 1e-12);
  // Driving backwards on a left turn of travel, the robot's left wheel is the outer one.
  EXPECT_LT(st.left_velocity, st.right_velocity);
  EXPECT_GT(std::abs(st.left_velocity), std::abs(st.right_velocity));
  EXPECT_LT(backwards.sample(0.1).acceleration, 0.0);  // speeding up backwards
  // Path::reversed() implies reversed driving too.
  const Trajectory from_path = Trajectory::generate(path.with_reversed(true), basic(3.0, 2.5));
  EXPECT_LT(from_path.sample(1.0).velocity, 0.0);
  EXPECT_GT(forwards.sample(1.0).velocity, 0.0);
}

TEST(Trajectory, SampleClampsOutsideItsDuration) {
  const Path path = make_path({line_piece(2.0)});
  const Trajectory trajectory = Trajectory::generate(path, basic());
  EXPECT_EQ(trajectory.sample(-1.0), trajectory.sample(0.0));
  EXPECT_EQ(trajectory.sample(std::nan("")), trajectory.sample(0.0));
  EXPECT_EQ(trajectory.sample(99.0), trajectory.sample(trajectory.duration()));
  EXPECT_DOUBLE_EQ(trajectory.end_state().s, 2.0);
  EXPECT_DOUBLE_EQ(trajectory.end_state().velocity, 0.0);
  EXPECT_DOUBLE_EQ(trajectory.end_state().t, trajectory.duration());
  EXPECT_DOUBLE_EQ(trajectory.start_state().velocity, 0.0);
}

TEST(Trajectory, TimeAtDistanceInvertsSampling) {
  const Path path = make_path({line_piece(1.0), arc_piece(1.0, 1.0), clothoid_piece(1.0, 1.0, -1.0)});
  Constraints c = basic();
  c.max_centripetal_acceleration = 1.5;
  const Trajectory trajectory = Trajectory::generate(path, c);
  for (double t = 0.0; t <= trajectory.duration(); t += 0.01) {
    const double s = trajectory.sample(t).s;
    EXPECT_NEAR(trajectory.time_at_distance(s), t, 1e-9) << "t = " << t;
  }
  EXPECT_EQ(trajectory.time_at_distance(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(trajectory.time_at_distance(100.0), trajectory.duration());
}

TEST(Trajectory, SampleDoesNotAllocate) {
  const Path path = make_path({line_piece(1.0), arc_piece(1.0, 1.0)});
  const Trajectory trajectory = Trajectory::generate(path, basic());
  AllocationCounter counter;
  double sum = 0.0;
  for (double t = 0.0; t < trajectory.duration(); t += 0.01) sum += trajectory.sample(t).velocity;
  sum += trajectory.time_at_distance(0.7);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

TEST(Trajectory, StatesLieOnThePath) {
  const Path path = make_path({line_piece(0.5), arc_piece(0.8, 2.0), wave_piece(3.0, 1.5, 1.5)});
  Constraints c = basic();
  c.max_centripetal_acceleration = 2.0;
  c.track_width = 0.6;
  c.max_wheel_speed = 3.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  const Violations v = check(trajectory, path, c);
  EXPECT_LT(v.geometry, 1e-9);
  EXPECT_TRUE(v.finite);
  EXPECT_LT(v.worst(), 1e-6);
}

TEST(Trajectory, JoinChainsMotionWithoutStopping) {
  const Path first = make_path({line_piece(2.0), arc_piece(1.0, 1.0)});
  const tread::PathSample end = first.sample(first.size() - 1);
  const Path second = make_path({arc_piece(1.0, 0.5), line_piece(2.0)}, 0.005, end.pose());
  Constraints a = basic();
  a.max_centripetal_acceleration = 2.0;
  a.track_width = 0.5;
  a.end_velocity = 1.2;
  Constraints b = a;
  b.start_velocity = 1.2;
  b.end_velocity = 0.0;
  const Trajectory t1 = Trajectory::generate(first, a);
  const Trajectory t2 = Trajectory::generate(second, b);
  const Trajectory both = t1.then(t2);
  EXPECT_DOUBLE_EQ(both.duration(), t1.duration() + t2.duration());
  EXPECT_DOUBLE_EQ(both.length(), t1.length() + t2.length());
  EXPECT_EQ(both.size(), t1.size() + t2.size());
  // At the joint the robot keeps moving at 1.2 m/s, and s and t continue.
  const TrajectoryState before = both.sample(t1.duration() - 1e-9);
  const TrajectoryState after = both.sample(t1.duration() + 1e-9);
  EXPECT_NEAR(before.velocity, 1.2, 1e-6);
  EXPECT_NEAR(after.velocity, 1.2, 1e-6);
  EXPECT_NEAR(after.s, t1.length(), 1e-6);
  EXPECT_NEAR(after.pose.x, before.pose.x, 1e-6);
  EXPECT_EQ(both.sample(t1.duration() + 0.5).pose, t2.sample(0.5).pose);
  EXPECT_DOUBLE_EQ(both.sample(t1.duration() + 0.5).t, t1.duration() + 0.5);
  EXPECT_NEAR(both.time_at_distance(t1.length() + 1.0), t1.duration() + t2.time_at_distance(1.0), 1e-12);
  EXPECT_NEAR(both.time_at_distance(1.0), t1.time_at_distance(1.0), 1e-12);
  EXPECT_EQ(both.end_state().velocity, 0.0);
  const Trajectory parts[] = {t1, t2};
  EXPECT_EQ(Trajectory::join(parts).duration(), both.duration());
}

TEST(Trajectory, JoinAllowsAStopAndReverse) {
  const Path forward = make_path({line_piece(1.0)});
  const Path back = make_path({line_piece(1.0)}, 0.005, {1.0, 0.0, tread::kPi}, true);
  const Trajectory out_and_back = Trajectory::generate(forward, basic()).then(Trajectory::generate(back, basic()));
  const TrajectoryState st = out_and_back.sample(out_and_back.duration() * 0.75);
  EXPECT_LT(st.velocity, 0.0);
  EXPECT_NEAR(st.pose.heading, 0.0, 1e-12);  // still facing +x, driving backwards
  EXPECT_NEAR(out_and_back.end_state().pose.x, 0.0, 1e-9);
}

TEST(Trajectory, JerkLimitedStraightLineIsTheOptimalSCurve) {
  const Path path = make_path({line_piece(6.0)});
  Constraints c = basic(2.0, 2.0);
  c.max_jerk = 10.0;
  const Trajectory trajectory = Trajectory::generate(path, c);
  // Rest to rest with both limits reached: T = L / v + v / a + a / j.
  EXPECT_NEAR(trajectory.duration(), 6.0 / 2.0 + 2.0 / 2.0 + 2.0 / 10.0, 1e-9);
  EXPECT_NEAR(trajectory.jerk_free_duration(), 6.0 / 2.0 + 2.0 / 2.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.1).jerk, 10.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.1).acceleration, 1.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.1).velocity, 0.05, 1e-9);
  EXPECT_NEAR(trajectory.sample(0.1).s, 10.0 * 0.001 / 6.0, 1e-12);
  EXPECT_NEAR(trajectory.sample(0.5).acceleration, 2.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(trajectory.duration() / 2).velocity, 2.0, 1e-9);
  const Violations v = check(trajectory, path, c);
  EXPECT_LT(v.worst(), 1e-9);
  for (double t = 0.0; t <= trajectory.duration(); t += 0.01) {
    const TrajectoryState st = trajectory.sample(t);
    const double back = trajectory.time_at_distance(st.s);
    EXPECT_NEAR(trajectory.sample(back).s, st.s, 1e-12);
    // Where the robot barely moves s no longer resolves t; elsewhere the time comes back.
    if (st.velocity > 0.05) {
      EXPECT_NEAR(back, t, 1e-9);
    }
  }
}

TEST(Trajectory, JerkLimitedCurveHoldsEveryLimitAndReportsTheJerkFreeTime) {
  const Path path = make_path({line_piece(1.0), arc_piece(0.8, 1.5), clothoid_piece(1.0, 1.25, -1.0),
                               arc_piece(-1.0, 1.0), line_piece(1.5)});
  Constraints c = basic(3.0, 2.5);
  c.max_centripetal_acceleration = 2.0;
  c.track_width = 0.6;
  c.max_wheel_speed = 3.0;
  c.max_jerk = 20.0;
  c.start_velocity = 0.5;
  c.end_velocity = 0.5;
  const Trajectory trajectory = Trajectory::generate(path, c);
  Constraints jerk_free = c;
  jerk_free.max_jerk = Constraints::kNoLimit;
  EXPECT_DOUBLE_EQ(trajectory.jerk_free_duration(), Trajectory::generate(path, jerk_free).duration());
  EXPECT_GT(trajectory.duration(), trajectory.jerk_free_duration());
  const Violations v = check(trajectory, path, c);
  EXPECT_LT(v.worst(), 1e-6) << "jerk " << v.jerk;
  EXPECT_NEAR(trajectory.start_state().velocity, 0.5, 1e-12);
  EXPECT_NEAR(trajectory.end_state().velocity, 0.5, 1e-12);
  EXPECT_NEAR(trajectory.start_state().acceleration, 0.0, 1e-12);
}

TEST(Trajectory, HeaderExamplesWorkAsWritten) {
  // The @code examples of trajectory.hpp and constraints.hpp.
  tread::Path path = tread::Path::quintic({{0, 0, 0}, {3, 2, 0}});
  tread::Trajectory trajectory = tread::Trajectory::generate(
      path, {.max_velocity = 3.0, .max_acceleration = 2.5, .max_centripetal_acceleration = 2.0,
             .track_width = 0.6, .max_wheel_speed = 3.0});
  tread::TrajectoryState state = trajectory.sample(0.5);
  EXPECT_GT(state.velocity, 0.0);
  tread::VelocityZone slow_at_intake{.start_distance = 2.0, .end_distance = 3.5, .max_velocity = 0.8};
  tread::Constraints limits{.max_velocity = 3.0,
                            .max_acceleration = 2.5,
                            .max_centripetal_acceleration = 2.0,
                            .track_width = 0.6,
                            .max_wheel_speed = 3.0};
  limits.velocity_zones = {slow_at_intake};
  const tread::Trajectory slowed = tread::Trajectory::generate(path, limits);
  EXPECT_GT(slowed.duration(), trajectory.duration());
  EXPECT_LE(slowed.sample(slowed.time_at_distance(3.0)).velocity, 0.8 + 1e-12);
}
