robocop_robot: 1
name: "robocop"
wheel_radius_m: 0.035
wheel_separation_m: 0.16
max_wheel_speed_radps: 12
motor_time_constant_s: 0.08
slip_noise: 0
length_m: 0.2
width_m: 0.2
tackle_speed_mps: 0.15
line_sensors:
  count: 5
  spacing_m: 0.015
  forward_m: 0.09
  spot_radius_m: 0.006
  noise: 12
  white_reading: 900
  dark_reading: 120
shooter:
  magazine: 20
  range_m: 2.5
  dispersion_deg: 0.4
  cooldown_s: 0.5
  muzzle_forward_m: 0.1
  muzzle_height_m: 0.12
camera:
  width_px: 320
  height_px: 240
  hfov_deg: 60
  height_m: 0.15
  tilt_deg: 15
  forward_m: 0.08
  rate_hz: 30
  stereo: false
  baseline_m: 0.06
  fx_px: 0
  fy_px: 0
  cx_px: 0
  cy_px: 0
  k1: 0
  k2: 0
  p1: 0
  p2: 0
  k3: 0
  auto_exposure: false
  exposure: -1
  gain: -1
  auto_white_balance: false
  white_balance_k: -1
course:  # what the robot is told of the course (the rules)
  target_diameter_m: 0.1
  target_height_m: 0.25
  wall_height_m: 0.3
---
robocop_robot: 1
