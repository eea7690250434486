#pragma once
// One registration function per layer; module.cpp calls them in dependency order.
#include <nanobind/nanobind.h>

namespace tread::bindings {
void bind_geometry(nanobind::module_& m);
void bind_path(nanobind::module_& m);
void bind_profile(nanobind::module_& m);
void bind_trajectory(nanobind::module_& m);
void bind_control(nanobind::module_& m);
void bind_kinematics(nanobind::module_& m);
void bind_odometry(nanobind::module_& m);
void bind_pose_estimator(nanobind::module_& m);
void bind_pursuit(nanobind::module_& m);
void bind_follow(nanobind::module_& m);
void bind_sim(nanobind::module_& m);
void bind_sim_model(nanobind::module_& m);
void bind_tracking(nanobind::module_& m);
void bind_symmetry(nanobind::module_& m);
void bind_chassis(nanobind::module_& m);
void bind_motion(nanobind::module_& m);
void bind_planning(nanobind::module_& m);
void bind_event_markers(nanobind::module_& m);
void bind_routine(nanobind::module_& m);
}  // namespace tread::bindings
