# One room with wall patches and a red light; only the required keys.
robocop_arena: 1
name: "one room"
rooms:
  - origin: [0, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.789, width_m: 0.45}
    exit: {wall: east, offset_m: 0.847, width_m: 0.45}
    line:
      - [0, 0.789]
      - [0.3, 0.789]
      - [0.994, 0.534]
      - [1.319, 0.42]
      - [1.7, 0.847]
      - [2, 0.847]
    targets:
      - {kind: hostage, at: [1.827, 0.513]}
      - {kind: criminal, at: [1.703, 1.335]}
      - {kind: hostage, at: [0.423, 1.3]}
    patches:
      - {kind: red_patch, wall: north, offset_m: 1.0, centre_z_m: 0.15, width_m: 0.12, height_m: 0.1}
      - {kind: green_patch, wall: south, offset_m: 0.6}
      - {kind: red_light, wall: south, offset_m: 1.399, centre_z_m: 0.169, width_m: 0.04, height_m: 0.04}
