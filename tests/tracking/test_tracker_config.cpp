#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "fourws/tracking/tracker.hpp"
#include "fourws/tracking/tracker_config.hpp"

#include "test_support/invalid_message.hpp"

using namespace fourws;
using namespace fourws::tracking;

namespace {

}  // namespace

TEST(TrackerConfig, DefaultsAreValid) { EXPECT_NO_THROW(TrackerConfig{}.validate()); }

TEST(TrackerConfig, BadFieldsAreNamed) {
  struct Case {
    const char* field;
    void (*mutate)(TrackerConfig&);
  };
  const Case cases[] = {
      {"limits.v_max", [](TrackerConfig& c) { c.limits.v_max = 0.0; }},
      {"limits.mu", [](TrackerConfig& c) { c.limits.mu = NAN; }},
      {"limits.steer_rate_max", [](TrackerConfig& c) { c.limits.steer_rate_max = -1.0; }},
      {"limits.steer_lag_tau", [](TrackerConfig& c) { c.limits.steer_lag_tau = -0.1; }},
      {"limits.drive_accel_max", [](TrackerConfig& c) { c.limits.drive_accel_max = INFINITY; }},
      {"dt", [](TrackerConfig& c) { c.dt = 0.0; }},
      {"weights.twist", [](TrackerConfig& c) { c.weights.twist = -1.0; }},
      {"weights.cross_track", [](TrackerConfig& c) {
         c.weights.cross_track = c.weights.along_track = c.weights.heading = 0.0;
       }},
      {"solver.horizon", [](TrackerConfig& c) { c.solver.horizon = 7; }},
      {"solver.horizon_steps", [](TrackerConfig& c) { c.solver.horizon_steps = 1; }},
      {"solver.horizon_steps", [](TrackerConfig& c) { c.solver.horizon_steps = 101; }},
      {"solver.horizon_dt", [](TrackerConfig& c) { c.solver.horizon_dt = 0.0; }},
      {"weights.steering", [](TrackerConfig& c) { c.weights.steering = -1.0; }},
      {"weights.terminal", [](TrackerConfig& c) { c.weights.terminal = NAN; }},
      {"solver.horizon", [](TrackerConfig& c) { c.solver.horizon = 0; }},
      {"solver.max_iterations", [](TrackerConfig& c) { c.solver.max_iterations = 0; }},
      {"solver.max_cpu_time", [](TrackerConfig& c) { c.solver.max_cpu_time = 0.0; }},
      {"solver.radius_min", [](TrackerConfig& c) { c.solver.radius_min = 0.0; }},
      {"solver.radius_max", [](TrackerConfig& c) { c.solver.radius_max = c.solver.radius_min; }},
      {"flip_hysteresis", [](TrackerConfig& c) { c.flip_hysteresis = 1.0; }},
      {"flip_drift", [](TrackerConfig& c) { c.flip_drift = -1e-3; }},
      {"flip_drift", [](TrackerConfig& c) { c.flip_drift = NAN; }},
      {"resteer_angle", [](TrackerConfig& c) { c.resteer_angle = 0.0; }},
      {"reference_margin", [](TrackerConfig& c) { c.reference_margin = 1.5; }},
      {"steer_lag_share", [](TrackerConfig& c) { c.steer_lag_share = -0.5; }},
      {"steer_lag_share", [](TrackerConfig& c) { c.steer_lag_share = NAN; }},
      {"slip_compensation_time", [](TrackerConfig& c) { c.slip_compensation_time = -1.0; }},
      {"slip_compensation_time", [](TrackerConfig& c) { c.slip_compensation_time = INFINITY; }},
      {"align_tolerance", [](TrackerConfig& c) { c.align_tolerance = 0.0; }},
  };
  for (const Case& k : cases) {
    TrackerConfig c;
    k.mutate(c);
    const std::string msg = invalidMessage([&] { c.validate(); });
    EXPECT_EQ(msg.rfind(k.field, 0), 0u) << "field " << k.field << " message '" << msg << "'";
  }
}

TEST(TrackerConfig, TrackerNames) {
  for (auto k : {TrackerKind::Ipopt, TrackerKind::Nlopt, TrackerKind::Direct, TrackerKind::Swerve,
                 TrackerKind::IpoptRBeta})
    EXPECT_EQ(parseTrackerKind(toString(k)), k);
  const std::string msg = invalidMessage([] { parseTrackerKind("mpc"); });
  EXPECT_NE(msg.find("tracker"), std::string::npos);
  EXPECT_NE(msg.find("mpc"), std::string::npos);
}
