# robocop arena file (format reference: docs/arena.md). Units: m, s, deg.
# The first room of the built-in default arena alone (`robocop arena --default`,
# rooms 1-3 cut, renamed "one room"): a whole mission in about 25 s of simulated
# time, for the recording and live-view tests (tests/unit/report/).
robocop_arena: 1
name: "one room"
seed: 12
geometry:
  wall_height_m: 0.3
  line_width_m: 0.025
  line_corner_radius_m: 0.15
  target_diameter_m: 0.1
  target_height_m: 0.25
  door_frame_m: 0.08
lighting:
  ambient: 0.1
  headlight_intensity: 0.6
  headlight_half_angle_deg: 35
  read_noise_dn: 2
  shot_noise_gain: 0.6
  colour_cast: [1, 1, 1]
  vignetting: 0
rules:
  criminal_down: 100
  hostage_safe: 50
  hostage_harmed: -200
  wall_collision: -10
  per_second_left: 1
  time_limit_s: 300
rooms:
  - # room 0
    origin: [0, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.6752824958636421, width_m: 0.45}
    exit: {wall: east, offset_m: 0.9039648028154632, width_m: 0.45}
    line:
      - [0, 0.6752824958636421]
      - [0.3, 0.6752824958636421]
      - [0.4706918503059976, 0.3490630353243155]
      - [1.7, 0.9039648028154632]
      - [2, 0.9039648028154632]
    targets:
      - {kind: criminal, at: [1.0229289253160556, 1.31796757340015]}
      - {kind: hostage, at: [1.6813081030146435, 0.46865814761882807]}
      - {kind: criminal, at: [1.8458669829035175, 0.2158351498941215]}
      - {kind: hostage, at: [0.9665636267709096, 0.24691668327972466]}
    patches:
      - {kind: green_patch, wall: south, offset_m: 1.2324134154225588, centre_z_m: 0.1298795144192735, width_m: 0.1047397977743783, height_m: 0.08069363467094909}
