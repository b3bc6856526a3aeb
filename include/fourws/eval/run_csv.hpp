#pragma once
/// @file run_csv.hpp
/// The run files of cli-and-formats.md: trajectory.csv (the plant's state at every control
/// step) and commands.csv (what the tracker sent), from a TrackingRun.

#include <ostream>
#include <string>

#include "fourws/eval/closed_loop.hpp"

namespace fourws::eval {

/// t,x,y,yaw,vx,vy,omega, then slip, cross_track, heading_error, delta1..4, V1..4 (actual),
/// then the tyres: slip_speed1..4 (m/s), slip_angle1..4 (rad), utilization1..4 (0 on the
/// kinematic plant).
void writeTrajectoryCsv(std::ostream& out, const TrackingRun& run);

/// What the tracker was given, in the trajectory's first columns: t, the measured pose, the
/// odometry twist, its residual (slip), cross_track and heading_error of the measured pose,
/// delta1..4, V1..4 (encoder readings), then delta_rate1..4.
void writeMeasurementsCsv(std::ostream& out, const TrackingRun& run);

/// t,R,beta,d,delta1..4,V1..4 (commanded), then mode, result, solve_us, iterations.
void writeCommandsCsv(std::ostream& out, const TrackingRun& run);

/// "inf" or the radius with 12 significant digits.
std::string formatRadius(double R);

}  // namespace fourws::eval
