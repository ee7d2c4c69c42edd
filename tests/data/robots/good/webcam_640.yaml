# A robot with a 640x480 webcam mounted higher and tilted more, and a longer gun.
robocop_robot: 1
name: "webcam bot"
camera:
  width_px: 640
  height_px: 480
  hfov_deg: 62.2
  height_m: 0.18
  tilt_deg: 20
shooter:
  range_m: 3
