#pragma once
// Shared by `fourws track` and `fourws bench track` (implemented in track_command.cpp): the
// path reader, the run folder writer and the JSON of metrics and limits.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fourws/pose.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/io/recorded_path.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws::cli {

/// Reads the path CSV of `fourws track` with the strict recorded-path reader (docs/replay.md):
/// no repairs; timed rows checked against the robot's speed and yaw-rate limits (+10 %);
/// untimed rows may be any distance apart (planned paths and hand-written waypoints);
/// columns besides x, y, yaw, t ignored with a warning unless `strict_columns`.
/// @throws std::invalid_argument "FILE:LINE: field 'NAME' ..." as readRecordedPath.
io::RecordedPath readTrackPath(const std::string& file,
                                     const tracking::TrackerConfig& config, bool strict_columns);

/// The metrics as JSON (SI units, the names of RunMetrics; the audit's per-kind counts under
/// "violations", its worst excesses under "violation_worst_excess").
nlohmann::json metricsJson(const eval::RunMetrics& m);

/// A run's fault report (summary.json "fault"): kind (the first injected fault's, "none"
/// without one), t, faults (every spec), detected, detected_at, stopped_at, distance_after,
/// result, check, wheel (1..4 or null); times null when they did not happen.
nlohmann::json faultJson(const eval::FaultReport& f);

/// An audit as JSON: steps, violating_steps, non_finite, violations and worst_excess per kind.
nlohmann::json auditJson(const eval::LimitAudit& audit);
/// "range 0, speed 0, friction 0, steer_rate 0, steer_accel 3, lead 0, drive_accel 0".
std::string auditText(const eval::LimitAudit& audit);

/// The robot and limits used: L, W, v_max, mu, g, steer_rate_max, ..., dt.
nlohmann::json limitsJson(const tracking::TrackerConfig& c);

/// Large malloc thresholds: Ipopt and MUMPS allocate and free their work space at every solve;
/// with glibc's defaults that memory goes back to the kernel each time and the page faults
/// cost more than the solve. Process-wide, so only the command-line tools call it.
void keepFreedMemory();

}  // namespace fourws::cli
