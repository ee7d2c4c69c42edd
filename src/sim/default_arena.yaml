# robocop arena file (format reference: docs/arena.md). Units: m, s, deg.
# The built-in default arena (embedded in the binary; `robocop arena --default`).
# Made by generate_arena(12) with 4 rooms, ambient 0.10 and distractors, renamed
# "default", and checked by eye on its map (docs/img/default_arena_map.png).
robocop_arena: 1
name: "default"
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
  - # room 1
    origin: [2, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.9039648028154632, width_m: 0.45}
    exit: {wall: east, offset_m: 0.6665000369464056, width_m: 0.45}
    line:
      - [2, 0.9039648028154632]
      - [2.3, 0.9039648028154632]
      - [3.1173282074996633, 0.9463042735018007]
      - [2.968165198072855, 0.24771047339214755]
      - [3.7, 0.6665000369464056]
      - [4, 0.6665000369464056]
    targets:
      - {kind: hostage, at: [2.245175926632851, 0.37419494026658723]}
      - {kind: criminal, at: [2.863321573100755, 1.3214962614216907]}
      - {kind: criminal, at: [3.1854481885384045, 1.1385444918264047]}
    patches:
      - {kind: green_patch, wall: east, offset_m: 0.09799449557344189, centre_z_m: 0.1503191420983918, width_m: 0.0942936087927585, height_m: 0.12944817608490894}
  - # room 2
    origin: [4, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.6665000369464056, width_m: 0.45}
    exit: {wall: north, offset_m: 1.212660541560326, width_m: 0.45}
    line:
      - [4, 0.6665000369464056]
      - [4.3, 0.6665000369464056]
      - [5.736541377334605, 0.22216082517378247]
      - [5.212660541560326, 1.2]
      - [5.212660541560326, 1.5]
    targets:
      - {kind: hostage, at: [4.760672711249298, 0.9684783877462845]}
      - {kind: criminal, at: [5.566286877845966, 1.263362654737941]}
      - {kind: hostage, at: [4.217684950587831, 1.2091184652604965]}
      - {kind: criminal, at: [4.251401848076485, 0.3039208562055482]}
    patches:
      - {kind: green_patch, wall: east, offset_m: 0.9621872864808122, centre_z_m: 0.1630541991164728, width_m: 0.11678169759786228, height_m: 0.07350949147814365}
  - # room 3
    origin: [4, 1.5]
    size: [2, 1.5]
    entrance: {wall: south, offset_m: 1.212660541560326, width_m: 0.45}
    exit: {wall: east, offset_m: 0.8759821823834104, width_m: 0.45}
    line:
      - [5.212660541560326, 1.5]
      - [5.212660541560326, 1.8]
      - [4.969221217510751, 2.3116130000040087]
      - [5.7, 2.37598218238341]
      - [6, 2.37598218238341]
    targets:
      - {kind: criminal, at: [4.277374312883713, 2.6041940572674154]}
      - {kind: criminal, at: [5.839723610054069, 1.6766044395524722]}
      - {kind: hostage, at: [4.674953920778381, 2.0408667582456474]}
      - {kind: criminal, at: [4.489056721301159, 1.9035001150650475]}
    patches:
      - {kind: red_patch, wall: north, offset_m: 0.38268783484348384, centre_z_m: 0.19307516128053018, width_m: 0.15075745916672018, height_m: 0.11121878226308439}
      - {kind: green_patch, wall: north, offset_m: 1.7800134523489435, centre_z_m: 0.133037657805165, width_m: 0.08564501367687269, height_m: 0.12969865893068894}
      - {kind: red_light, wall: south, offset_m: 1.6961817424956482, centre_z_m: 0.17514464565675603, width_m: 0.04, height_m: 0.04}
