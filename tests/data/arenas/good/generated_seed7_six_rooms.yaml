# robocop arena file (format reference: docs/arena.md). Units: m, s, deg.
robocop_arena: 1
name: "generated-7"
seed: 7
geometry:
  wall_height_m: 0.3
  line_width_m: 0.025
  line_corner_radius_m: 0.15
  target_diameter_m: 0.1
  target_height_m: 0.25
  door_frame_m: 0.08
lighting:
  ambient: 0.3
  headlight_intensity: 0.6
  headlight_half_angle_deg: 35
  read_noise_dn: 2
  shot_noise_gain: 0.6
  colour_cast: [1, 1, 1]  # B, G, R gains
  vignetting: 0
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
robot:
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
    entrance: {wall: west, offset_m: 0.828224828050079, width_m: 0.45}
    exit: {wall: north, offset_m: 1.3022684410700136, width_m: 0.45}
    line:
      - [0, 0.828224828050079]
      - [0.3, 0.828224828050079]
      - [0.46413985733487706, 0.3617237686656697]
      - [1.3022684410700136, 1.2]
      - [1.3022684410700136, 1.5]
    targets:
      - {kind: criminal, at: [1.5057770767390308, 0.4688726130926587]}
      - {kind: hostage, at: [1.1749013018629335, 0.5120282278265611]}
      - {kind: hostage, at: [1.0714392601958824, 0.21649640755869742]}
      - {kind: hostage, at: [1.785479947247062, 0.5088742890088018]}
      - {kind: hostage, at: [1.7442161400585228, 0.2278510521168553]}
      - {kind: criminal, at: [1.4539645614687915, 0.8673090905999037]}
      - {kind: criminal, at: [1.727524446711603, 1.2110558470718829]}
    patches:
      - {kind: red_patch, wall: north, offset_m: 0.5101225525032809, centre_z_m: 0.1611421301551288, width_m: 0.12323312889377243, height_m: 0.08012324431917353}
      - {kind: green_patch, wall: east, offset_m: 0.8157848214056891, centre_z_m: 0.20743909821797765, width_m: 0.1522422510660978, height_m: 0.10643330624723421}
  - # room 1
    origin: [0, 1.5]
    size: [2, 1.5]
    entrance: {wall: south, offset_m: 1.3022684410700136, width_m: 0.45}
    exit: {wall: east, offset_m: 0.9414355087448967, width_m: 0.45}
    line:
      - [1.3022684410700136, 1.5]
      - [1.3022684410700136, 1.8]
      - [0.9683916509507687, 1.8128281554579928]
      - [0.4338576503112116, 2.5928600586627577]
      - [1.7, 2.4414355087448967]
      - [2, 2.4414355087448967]
    targets:
      - {kind: hostage, at: [0.31291996289588864, 1.6730997764824662]}
      - {kind: hostage, at: [0.2683829820478044, 2.3475327614763803]}
      - {kind: hostage, at: [1.7891227596088464, 1.6954767478010337]}
      - {kind: criminal, at: [1.363033029829678, 2.78758371309053]}
    patches:
      - {kind: red_patch, wall: north, offset_m: 1.318333766321511, centre_z_m: 0.161107260557388, width_m: 0.08063058450631677, height_m: 0.13405367456743683}
      - {kind: green_patch, wall: west, offset_m: 0.4045843973651725, centre_z_m: 0.08697050884019272, width_m: 0.14083358921545722, height_m: 0.09770700459492732}
  - # room 2
    origin: [2, 1.5]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.9414355087448967, width_m: 0.45}
    exit: {wall: east, offset_m: 0.5786933110021982, width_m: 0.45}
    line:
      - [2, 2.4414355087448967]
      - [2.3, 2.4414355087448967]
      - [3.7539008750916634, 2.660216191749261]
      - [3.7, 2.078693311002198]
      - [4, 2.078693311002198]
    targets:
      - {kind: hostage, at: [3.4795289172678228, 1.726858864850665]}
      - {kind: criminal, at: [2.4877118542007635, 1.9204748189922152]}
      - {kind: hostage, at: [2.9968317287556214, 2.1000195660393572]}
      - {kind: hostage, at: [2.183785172115717, 2.0246441543248093]}
      - {kind: criminal, at: [2.6681398488687393, 2.0305607379313897]}
      - {kind: hostage, at: [2.2678689047343785, 1.9387451595648624]}
    patches:
      - {kind: green_patch, wall: north, offset_m: 0.43877764386639495, centre_z_m: 0.22250299813275987, width_m: 0.11466448964518271, height_m: 0.0967298959643403}
  - # room 3
    origin: [4, 1.5]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.5786933110021982, width_m: 0.45}
    exit: {wall: north, offset_m: 0.9142988082312486, width_m: 0.45}
    line:
      - [4, 2.078693311002198]
      - [4.3, 2.078693311002198]
      - [5.092345252606993, 1.9074492454467449]
      - [4.914298808231249, 2.7]
      - [4.914298808231249, 3]
    targets:
      - {kind: hostage, at: [5.765236159511237, 2.3940802221784048]}
      - {kind: criminal, at: [5.2700913463343175, 1.786436639440352]}
      - {kind: hostage, at: [4.298660227087669, 2.547768744144357]}
      - {kind: hostage, at: [5.504780935602509, 1.7138895979223885]}
    patches:
      - {kind: red_patch, wall: south, offset_m: 0.5961518781804351, centre_z_m: 0.09573922897097276, width_m: 0.08533707768071469, height_m: 0.11604877761415668}
      - {kind: green_patch, wall: south, offset_m: 1.7787192591191388, centre_z_m: 0.19248546914368242, width_m: 0.14434944169227373, height_m: 0.08104159788722584}
      - {kind: red_light, wall: south, offset_m: 1.0290971285644035, centre_z_m: 0.21693096364926887, width_m: 0.04, height_m: 0.04}
  - # room 4
    origin: [4, 3]
    size: [2, 1.5]
    entrance: {wall: south, offset_m: 0.9142988082312486, width_m: 0.45}
    exit: {wall: north, offset_m: 1.0368171626991618, width_m: 0.45}
    line:
      - [4.914298808231249, 3]
      - [4.914298808231249, 3.3]
      - [5.470881986193118, 4.194816324781906]
      - [5.036817162699162, 4.2]
      - [5.036817162699162, 4.5]
    targets:
      - {kind: hostage, at: [5.413679983395778, 3.1595751506341427]}
      - {kind: criminal, at: [4.5077798436783665, 3.479700461294124]}
      - {kind: hostage, at: [4.164941126413815, 3.517145536715404]}
      - {kind: hostage, at: [4.3520443304532686, 3.2983756404842524]}
    patches:
      - {kind: green_patch, wall: east, offset_m: 1.0198945413122602, centre_z_m: 0.21565986430845469, width_m: 0.14033634752634158, height_m: 0.069294781863137}
  - # room 5
    origin: [4, 4.5]
    size: [2, 1.5]
    entrance: {wall: south, offset_m: 1.0368171626991618, width_m: 0.45}
    exit: {wall: east, offset_m: 0.8404247007477894, width_m: 0.45}
    line:
      - [5.036817162699162, 4.5]
      - [5.036817162699162, 4.8]
      - [5.127455937128344, 5.706810144900592]
      - [5.7, 5.340424700747789]
      - [6, 5.340424700747789]
    targets:
      - {kind: criminal, at: [4.485220009714426, 5.5574226358355725]}
      - {kind: criminal, at: [4.420922140756147, 5.1832603419401915]}
      - {kind: criminal, at: [5.434785011775474, 5.0786233455055]}
      - {kind: hostage, at: [4.224582260147612, 5.500321232795546]}
      - {kind: criminal, at: [5.546617042743373, 4.848554568486389]}
      - {kind: hostage, at: [4.724068041888337, 5.420680130552604]}
    patches:
      - {kind: red_patch, wall: west, offset_m: 1.0552615140455857, centre_z_m: 0.0765333567970998, width_m: 0.136839068737322, height_m: 0.11032633664367276}
      - {kind: green_patch, wall: west, offset_m: 1.065964275950795, centre_z_m: 0.17271413459033158, width_m: 0.14412317929325277, height_m: 0.12085650594009939}
