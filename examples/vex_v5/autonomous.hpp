#pragma once
/** @file The autonomous routine of the VEX V5 example, and the route it drives. */
#include <vector>

#include "tread/geometry/pose2.hpp"

/** PROS runs this in the autonomous period (its main.h declares it extern "C" too). */
extern "C" void autonomous();

/** The waypoints autonomous() drives through: x, y (m), heading (rad); the first is the start. */
std::vector<tread::Pose2> autonomous_route();
