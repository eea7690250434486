#include "tread/follow/telemetry.hpp"

#include <array>

namespace tread {
namespace {

using Kind = TelemetryKind;
using R = TelemetryRecord;

double as_double(std::size_t value) noexcept { return static_cast<double>(value); }
double as_double(bool value) noexcept { return value ? 1.0 : 0.0; }

// One entry per column: the name says where the value lives in the record.
constexpr std::array kColumns = {
    TelemetryColumn{"time", Kind::real, [](const R& r) noexcept { return r.pursuit.time; }},
    TelemetryColumn{"dt", Kind::real, [](const R& r) noexcept { return r.dt; }},
    TelemetryColumn{"left_distance", Kind::real, [](const R& r) noexcept { return r.left_distance; }},
    TelemetryColumn{"right_distance", Kind::real, [](const R& r) noexcept { return r.right_distance; }},
    TelemetryColumn{"imu_heading", Kind::real, [](const R& r) noexcept { return r.imu_heading; }},
    TelemetryColumn{"x", Kind::real, [](const R& r) noexcept { return r.odometry.pose.x; }},
    TelemetryColumn{"y", Kind::real, [](const R& r) noexcept { return r.odometry.pose.y; }},
    TelemetryColumn{"heading", Kind::real, [](const R& r) noexcept { return r.odometry.pose.heading; }},
    TelemetryColumn{"velocity", Kind::real,
                    [](const R& r) noexcept { return r.odometry.velocity_robot.x; }},
    TelemetryColumn{"angular_velocity", Kind::real,
                    [](const R& r) noexcept { return r.odometry.angular_velocity; }},
    TelemetryColumn{"odometry_faults", Kind::integer,
                    [](const R& r) noexcept { return static_cast<double>(r.odometry.faults); }},
    TelemetryColumn{"consecutive_rejections", Kind::integer,
                    [](const R& r) noexcept {
                      return static_cast<double>(r.odometry.consecutive_rejections);
                    }},
    TelemetryColumn{"left_measured_velocity", Kind::real,
                    [](const R& r) noexcept { return r.left_measured_velocity; }},
    TelemetryColumn{"right_measured_velocity", Kind::real,
                    [](const R& r) noexcept { return r.right_measured_velocity; }},
    TelemetryColumn{"v", Kind::real, [](const R& r) noexcept { return r.pursuit.v; }},
    TelemetryColumn{"omega", Kind::real, [](const R& r) noexcept { return r.pursuit.omega; }},
    TelemetryColumn{"acceleration", Kind::real, [](const R& r) noexcept { return r.pursuit.acceleration; }},
    TelemetryColumn{"angular_acceleration", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.angular_acceleration; }},
    TelemetryColumn{"left_target_velocity", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.left_velocity; }},
    TelemetryColumn{"right_target_velocity", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.right_velocity; }},
    TelemetryColumn{"left_target_acceleration", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.left_acceleration; }},
    TelemetryColumn{"right_target_acceleration", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.right_acceleration; }},
    TelemetryColumn{"curvature", Kind::real, [](const R& r) noexcept { return r.pursuit.curvature; }},
    TelemetryColumn{"reference_curvature", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.reference_curvature; }},
    TelemetryColumn{"reference_time", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.reference_time; }},
    TelemetryColumn{"reference_velocity", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.reference_velocity; }},
    TelemetryColumn{"closest_x", Kind::real, [](const R& r) noexcept { return r.pursuit.closest.x; }},
    TelemetryColumn{"closest_y", Kind::real, [](const R& r) noexcept { return r.pursuit.closest.y; }},
    TelemetryColumn{"closest_s", Kind::real, [](const R& r) noexcept { return r.pursuit.closest.s; }},
    TelemetryColumn{"closest_heading", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.closest.heading; }},
    TelemetryColumn{"closest_index", Kind::integer,
                    [](const R& r) noexcept { return as_double(r.pursuit.closest_index); }},
    TelemetryColumn{"lookahead_x", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.lookahead_point.x; }},
    TelemetryColumn{"lookahead_y", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.lookahead_point.y; }},
    TelemetryColumn{"lookahead_s", Kind::real, [](const R& r) noexcept { return r.pursuit.lookahead_s; }},
    TelemetryColumn{"lookahead_distance", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.lookahead_distance; }},
    TelemetryColumn{"lookahead_source", Kind::integer,
                    [](const R& r) noexcept { return static_cast<double>(r.pursuit.lookahead_source); }},
    TelemetryColumn{"cross_track_error", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.cross_track_error; }},
    TelemetryColumn{"along_track_error", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.along_track_error; }},
    TelemetryColumn{"heading_error", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.heading_error; }},
    TelemetryColumn{"distance_to_goal", Kind::real,
                    [](const R& r) noexcept { return r.pursuit.distance_to_goal; }},
    TelemetryColumn{"visited_segments", Kind::integer,
                    [](const R& r) noexcept { return as_double(r.pursuit.visited_segments); }},
    TelemetryColumn{"global_search", Kind::flag,
                    [](const R& r) noexcept { return as_double(r.pursuit.global_search); }},
    TelemetryColumn{"limited", Kind::flag, [](const R& r) noexcept { return as_double(r.pursuit.limited); }},
    TelemetryColumn{"input_rejected", Kind::flag,
                    [](const R& r) noexcept { return as_double(r.pursuit.input_rejected); }},
    TelemetryColumn{"state", Kind::integer,
                    [](const R& r) noexcept { return static_cast<double>(r.pursuit.state); }},
    TelemetryColumn{"done", Kind::flag, [](const R& r) noexcept { return as_double(r.pursuit.done); }},
    TelemetryColumn{"exit_reason", Kind::integer,
                    [](const R& r) noexcept { return static_cast<double>(r.pursuit.exit_reason); }},
    TelemetryColumn{"fault", Kind::integer,
                    [](const R& r) noexcept { return static_cast<double>(r.pursuit.fault); }},
    TelemetryColumn{"left_feedforward", Kind::real, [](const R& r) noexcept { return r.left_feedforward; }},
    TelemetryColumn{"right_feedforward", Kind::real,
                    [](const R& r) noexcept { return r.right_feedforward; }},
    TelemetryColumn{"left_p", Kind::real, [](const R& r) noexcept { return r.left_pid.p; }},
    TelemetryColumn{"left_i", Kind::real, [](const R& r) noexcept { return r.left_pid.i; }},
    TelemetryColumn{"left_d", Kind::real, [](const R& r) noexcept { return r.left_pid.d; }},
    TelemetryColumn{"right_p", Kind::real, [](const R& r) noexcept { return r.right_pid.p; }},
    TelemetryColumn{"right_i", Kind::real, [](const R& r) noexcept { return r.right_pid.i; }},
    TelemetryColumn{"right_d", Kind::real, [](const R& r) noexcept { return r.right_pid.d; }},
    TelemetryColumn{"left_voltage", Kind::real, [](const R& r) noexcept { return r.left_voltage; }},
    TelemetryColumn{"right_voltage", Kind::real, [](const R& r) noexcept { return r.right_voltage; }},
    TelemetryColumn{"wheel_velocity_rejected", Kind::flag,
                    [](const R& r) noexcept { return as_double(r.wheel_velocity_rejected); }},
    TelemetryColumn{"voltage_limited", Kind::flag,
                    [](const R& r) noexcept { return as_double(r.voltage_limited); }},
};

}  // namespace

std::span<const TelemetryColumn> telemetry_columns() noexcept { return kColumns; }

TelemetryBuffer::TelemetryBuffer(std::size_t capacity) : records_(capacity) {}

void TelemetryBuffer::push(const TelemetryRecord& record) noexcept {
  const std::size_t n = records_.size();
  if (n == 0) return;
  if (size_ < n) {
    records_[(head_ + size_) % n] = record;
    ++size_;
    return;
  }
  records_[head_] = record;  // overwrite the oldest
  head_ = (head_ + 1) % n;
  ++dropped_;
}

void TelemetryBuffer::clear() noexcept {
  head_ = 0;
  size_ = 0;
  dropped_ = 0;
}

const TelemetryRecord& TelemetryBuffer::operator[](std::size_t i) const noexcept {
  return records_[(head_ + i) % records_.size()];
}

}  // namespace tread
