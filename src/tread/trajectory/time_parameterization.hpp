#pragma once
// Internal: the time parameterization of a Path (docs/derivations/time_parameterization.md).
// Not installed; Trajectory::generate is the public entry point.
#include <cstddef>
#include <span>
#include <vector>

#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread::detail {

/** The arc-length grid the parameterization runs on: the path's samples plus inserted nodes. */
struct Grid {
  std::vector<Trajectory::GridPoint> points;  // the path's interpolation at each node
  std::vector<double> margin;   // per segment: how far |κ| may rise above the chord of its node values, 1/m (eq. 11)
  std::vector<unsigned char> joint;  // per segment: a joint step, whose curve has the far end's κ (eq. 11c)
  // wmargin, dmargin, wcurve, wslope: filled only when the constraints have a wheel acceleration
  // or a jerk limit (their only readers: segment_rows() and the jerk-limited mode), else empty.
  std::vector<double> wmargin;  // per segment: |κ - chord of the node values| bound (both sides), 1/m (eq. 11b)
  std::vector<double> dmargin;  // per segment: |dκ/ds - chord slope| bound, 1/m² (eq. 11b)
  // Per segment, for the wheel rows (eq. 12b): the wheel acceleration of the curve leaves the line
  // through its node values (with the nodes' κ and dκ/ds) by at most (|a| wcurve + u wslope) w/2.
  std::vector<double> wcurve;   // 1/m
  std::vector<double> wslope;   // 1/m²
  std::vector<std::size_t> stops;  // sorted nodes where the curve's curvature jumps (eq. 12c)
  // The curve on a joint step is the next waypoint segment's, which the path's cubic there does
  // not follow: the step's grid segments [first, last) bound |κ| by the curve's `reach` too
  // (eq. 11c), and their wheel rows take the curvature and dκ/ds of the sample that ends the
  // step, the curve's own (eq. 12d).
  struct JointCurve {
    std::size_t first = 0, last = 0;
    double curvature = 0.0, dcurvature = 0.0;
    double reach = 0.0;  // |κ| of the curve on the step at most, 1/m
  };
  std::vector<JointCurve> joint_curves;  // sorted by first
  std::size_t size() const noexcept { return points.size(); }
  double s(std::size_t i) const noexcept { return points[i].s; }
  double curvature(std::size_t i) const noexcept { return points[i].curvature; }
};

/**
 * Largest loss of u = v² the grid accepts where a velocity limit binds, relative, from the chord
 * (eq. 10) and from the curvature margin (eq. 11) each (eq. 14a).
 */
inline constexpr double kGridLoss = 2e-3;

/**
 * Most pieces one path segment is divided into: beyond, the curvature varies so fast (a
 * singular end, wild from_samples data) that finer steps buy nothing; the margins keep the limits.
 */
inline constexpr std::size_t kMaxPiecesPerSegment = 256;

/** Most nodes a grid takes (bounded memory); beyond it the steps are coarser than kGridLoss. */
inline constexpr std::size_t kMaxGridNodes = 1'000'000;

/** Longest grid segment in the modes that keep a fine grid (jerk limit, wheel acceleration), m. */
inline constexpr double kFineGridSpacing = 0.005;

/** Velocity zone boundaries inside (0, length), sorted, none within 1e-9 m of another: the grid
 * gets a node at each (eq. 14). */
std::vector<double> zone_splits(const Constraints& c, double length);

/** Sort split points and drop each one within 1e-9 m of the one before it (one grid node each). */
void sort_unique_splits(std::vector<double>& splits);

/** How finely a grid follows the wheel acceleration rows where they can bind (eq. 14c): the share
 * of a segment's one acceleration its rows may cost, and how many times |κ'| d w/2 the change of
 * a row counts (3: the factors 1 ∓ κ w/2 and the growth of u in the u κ' w/2 term). */
struct WheelGrid {
  double loss = 0.0025;
  double growth = 3.0;
};
/** The jerk mode's (eq. 15-25): its average is not near the wheel optimum, and finer steps only
 * move its heuristics (the jerk-free mode's rule made 21 of the first 300 sweep requests slower,
 * one by 4 %). */
inline constexpr WheelGrid kJerkWheelGrid{0.005, 1.0};

/**
 * The highest u = v² any motion that keeps the limits of c (without a wheel acceleration limit)
 * can reach on each path segment (eq. 14d): the passes of eq. 7-8 on the path's samples under
 * the velocity limits at the samples themselves (not the chords: an upper bound of the optimum
 * there), and inside a segment the peak of accelerating from its start and braking into its end.
 * Empty when those passes find the start or end speed infeasible.
 */
std::vector<double> segment_peaks(const Path& path, const Constraints& c);

/**
 * The path's samples, with every point of `splits` (sorted, inside (0, length)) inserted, each
 * path segment divided evenly where a limit of c can bind so that the chord and margin losses
 * stay below kGridLoss (and into steps of at most max_spacing, and as finely as `wheel` asks
 * where the wheel acceleration can bind, eq. 14c), and a node at every zero of the curvature.
 * With `peaks` (segment_peaks(), one per path segment), a segment whose lowest possible chord
 * bound stays above its peak is not divided (eq. 14d). Inserted points take the path's own
 * interpolation, so the grid describes exactly the path's curve.
 */
Grid build_grid(const Path& path, std::span<const double> splits, const Constraints& c,
                double max_spacing, WheelGrid wheel = {}, std::span<const double> peaks = {});

/**
 * The jerk-free plan on `grid` (eq. 5-13) as a Trajectory, capped by `ceiling`'s speeds where
 * given (eq. 14b; not at the ends), with the wheel acceleration rows when c has that limit.
 * @throws InvalidArgument when the request is infeasible on this grid (the solve names the limit).
 */
Trajectory plan_on_grid(Grid grid, const Path& path, const Constraints& c, bool reversed,
                        const Trajectory* ceiling = nullptr);

/** Which limit bounds the speed at a node (for diagnostics). */
enum class LimitKind { none, max_velocity, velocity_zone, centripetal, angular, wheel_speed, jerk_hold };

/** Result of the jerk-free parameterization on a grid. */
struct Plan {
  std::vector<double> v;   // speed at each node, m/s
  std::vector<double> t;   // time at each node, s (only with SolveInput::with_times)
  std::vector<double> a;   // tangential acceleration on each segment, m/s² (size n - 1, idem)
};

/** Fills plan.t and plan.a from plan.v (eq. 4). */
void add_times(const Grid& grid, Plan& plan);

/**
 * Per-segment chord bounds on u = v² (eq. 9-11): T0[j] at the start of segment j, T1[j] at its
 * end, such that u linear in s between T0 and T1 stays below every velocity limit on the segment.
 */
struct SegmentBounds {
  std::vector<double> start, end;
};
SegmentBounds segment_bounds(const Grid& grid, const Constraints& c);

/** Options of one solve (the jerk-limited mode tightens them). */
struct SolveInput {
  const Grid* grid = nullptr;
  const Constraints* constraints = nullptr;
  const Path* path = nullptr;        // for diagnostics (waypoint segments)
  std::vector<double> node_bound;    // u <= node_bound[i]
  std::vector<LimitKind> hold;       // optional: nodes whose bound is a jerk hold (else empty)
  std::vector<double> accel;         // optional per-segment acceleration limit (else constant)
  std::vector<double> decel;         // optional per-segment deceleration limit (else constant)
  bool wheel_acceleration_rows = false;  // apply the exact wheel acceleration rows (eq. 12)
  bool with_times = false;               // also fill Plan::t and Plan::a
};

/**
 * Forward-backward passes (eq. 5-8, 12-13) and the node times.
 * @throws InvalidArgument when the start or end velocity is infeasible, naming the constraint.
 */
Plan solve(const SolveInput& input);

/**
 * Builds the public object from a jerk-free plan (one part). With bounds (and no wheel
 * acceleration rows) each segment is refined to the exact optimum inside it (eq. 13a).
 */
Trajectory make_trajectory(Grid grid, const Plan& plan, const Constraints& c, bool reversed,
                           const SegmentBounds* bounds, const std::vector<double>* node_bound);


/** The jerk-limited trajectory (eq. 15-20). */
Trajectory make_jerk_limited(const Path& path, const Constraints& c, bool reversed,
                             double jerk_free_duration);

}  // namespace tread::detail

namespace tread {
/** The one place that assembles a Trajectory's private storage. */
struct TrajectoryBuilder {
  /** A one-part trajectory; segments end with a terminal entry at t = duration. */
  static Trajectory single(std::vector<Trajectory::GridPoint> grid,
                           std::vector<Trajectory::Segment> segments, bool reversed,
                           double track_width, double jerk_free_duration);
  /** Sets what Trajectory::jerk_free_duration() reports. */
  static void set_jerk_free_duration(Trajectory& t, double duration) noexcept { t.jerk_free_duration_ = duration; }
  /** The grid of a one-part trajectory. */
  static std::span<const Trajectory::GridPoint> grid(const Trajectory& t) noexcept {
    return t.parts_.front().grid;
  }
  /** The pieces of a one-part trajectory (the last is the terminal entry). */
  static std::span<const Trajectory::Segment> segments(const Trajectory& t) noexcept {
    return t.parts_.front().segments;
  }
};
}  // namespace tread
