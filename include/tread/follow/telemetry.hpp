#pragma once
/**
 * @file
 * Telemetry of the Follower: one TelemetryRecord per tick holding every quantity the tick used
 * or decided, a fixed-capacity ring buffer of them for the robot, and a table of named columns
 * (the same names in C++, in Python's numpy arrays and in CSV headers).
 */
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tread/control/pid.hpp"
#include "tread/odometry/odometry_output.hpp"
#include "tread/pursuit/pure_pursuit.hpp"

namespace tread {

/** Everything one Follower tick read, estimated and commanded. */
struct TelemetryRecord {
  double dt = 0.0;              ///< s, as given to the tick
  double left_distance = 0.0;   ///< m, the encoder reading as given (may be NaN: a fault)
  double right_distance = 0.0;  ///< m
  /** rad, the IMU reading as given; NaN when the tick had none. */
  double imu_heading = 0.0;
  OdometryOutput odometry;      ///< the pose estimate and the reading's faults
  double left_measured_velocity = 0.0;   ///< m/s, wheel speed the left loop used
  double right_measured_velocity = 0.0;  ///< m/s
  /**
   * A wheel-speed reading was given but not finite or faster than max_wheel_speed_reading: the
   * speed from the encoders was used instead.
   */
  bool wheel_velocity_rejected = false;
  PursuitOutput pursuit;        ///< the pursuit's decisions (targets, errors, state)
  double left_feedforward = 0.0;   ///< V, motor model voltage for the left target
  double right_feedforward = 0.0;  ///< V
  PidTerms left_pid;            ///< the left velocity loop's terms (output includes feedforward)
  PidTerms right_pid;           ///< the right velocity loop's terms
  double left_voltage = 0.0;    ///< V, the command sent, finite and within the battery voltage
  double right_voltage = 0.0;   ///< V
  /** A voltage was clamped to the battery, or replaced by 0 because it was not finite. */
  bool voltage_limited = false;
};

/** How a telemetry column should be stored (all are read as double). */
enum class TelemetryKind : std::uint8_t {
  real,     ///< float64
  integer,  ///< an index, a count or an enum's value (int64)
  flag,     ///< a bool (0 or 1)
};

/** One named column of telemetry: its name, its kind and how to read it from a record. */
struct TelemetryColumn {
  std::string_view name;   ///< snake_case, the name used in Python and CSV
  TelemetryKind kind = TelemetryKind::real;
  double (*get)(const TelemetryRecord&) noexcept = nullptr;
};

/**
 * The columns of a TelemetryRecord, in a fixed order (time first): names 1:1 with the fields,
 * flattened ("x" is odometry.pose.x, "cross_track_error" is pursuit.cross_track_error,
 * "left_target_velocity" is pursuit.left_velocity, "left_p" is left_pid.p, ...).
 */
std::span<const TelemetryColumn> telemetry_columns() noexcept;

/**
 * A ring buffer of the last `capacity` records, sized once: push() never allocates and, when
 * full, overwrites the oldest record (dropped() counts them).
 * @code
 * tread::TelemetryBuffer log(3000);   // 30 s at 10 ms
 * log.push(record);
 * for (std::size_t i = 0; i < log.size(); ++i) send(log[i]);  // oldest first
 * @endcode
 */
class TelemetryBuffer {
 public:
  /** @param capacity records kept; 0 keeps none (push does nothing). */
  explicit TelemetryBuffer(std::size_t capacity);
  /** Appends a record, overwriting the oldest when full. */
  void push(const TelemetryRecord& record) noexcept;
  /** Forgets every record (the storage is kept). */
  void clear() noexcept;
  /** The i-th record kept, oldest first (i < size()). */
  const TelemetryRecord& operator[](std::size_t i) const noexcept;
  /** The newest record (size() > 0). */
  const TelemetryRecord& back() const noexcept { return (*this)[size_ - 1]; }
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return records_.size(); }
  /** Records overwritten because the buffer was full. */
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<TelemetryRecord> records_;
  std::size_t head_ = 0;  // index of the oldest record
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace tread
