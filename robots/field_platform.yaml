# A larger agricultural 4WS4WD field platform (row crops, wheels straddling a 1.5 m bed).
# ILLUSTRATIVE ASSUMPTIONS THROUGHOUT: this is not a real product's specification. The figures
# are chosen to be plausible for a slow, heavy electric field robot (wheel hub or geared
# drives, soil with lower and more variable grip, slower steering than an indoor base), so
# that planning and tracking can be exercised on a robot of a different scale and dynamics
# than the paper's. Schema: docs/robot-config.md.
name: field_platform

L: 1.60           # m, between front and rear contact points
W: 1.50           # m, between left and right contact points (a 1.5 m track)

footprint:
  length: 2.00    # m, frame and implement overhang
  width: 1.80     # m, outside the tyres
  margin: 0.10    # m, slower and less precise: a wider safety margin

v_max: 1.5        # m/s per wheel
mu: 0.45          # soil: lower than rubber on concrete
g: 9.81
steer_rate_max: 1.0       # rad/s, geared steering of a heavy module
steer_accel_max: 5.0      # rad/s^2
steer_range: [-90deg, 90deg]
drive_accel_max: 0.5      # m/s^2

actuators:
  preset: default
  steer_lag_tau: 0.15             # s
  drive_speed_max: 2.0            # m/s
  steer_bias_sigma: 0.5deg        # uncalibrated steering offsets, drawn from the seed
  steer_noise_sigma: 0.3deg
  speed_noise_sigma: 0.02         # m/s

tracker:
  dt: 0.05                 # s, 20 Hz on a slower machine
  # The reference profile uses 60% of the limits (library default 90%): with only 0.5 m/s^2 of
  # drive and 1 rad/s of steering, 10% left too little to catch up a lag or to turn the
  # heading back (on a yard path with heading changes, measured: cross-track RMS 1.08 m at
  # 0.9, 18 mm at 0.7, 1.5 mm at 0.6; the run takes 83 s instead of 75 s).
  reference_margin: 0.6
  solver:
    horizon: 3
    horizon_step: 0.2
  finish_position_tolerance: 0.05
  finish_heading_tolerance: 2deg
  finish_timeout: 3.0
