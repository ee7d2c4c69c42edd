robocop_arena: 1
name: "two rooms"
rooms:
  - origin: [0, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.789, width_m: 0.45}
    exit: {wall: east, offset_m: 0.847, width_m: 0.45}
    line:
      - [0, 0.789]
      - [0.3, 0.789]
      - [1.363, 1.28]
      - [1.7, 0.847]
      - [2, 0.847]
    targets:
      - {kind: hostage, at: [1.703, 1.335]}
      - {kind: hostage, at: [0.389, 0.501]}
      - {kind: hostage, at: [0.423, 1.3]}
      - {kind: hostage, at: [1.677, 0.357]}
  - origin: [2, 0]
    size: [2, 1.5]
    entrance: {wall: west, offset_m: 0.847, width_m: 0.45}
    exit: {wall: east, offset_m: 0.595, width_m: 0.45}
    line:
      - [2, 0.847]
      - [2.3, 0.847]
      - [3.078, 0.281]
      - [3.7, 0.595]
      - [4, 0.595]
    targets:
      - {kind: criminal, at: [3.526, 1.123]}
      - {kind: hostage, at: [3.831, 1.119]}
      - {kind: criminal, at: [3.093, 0.688]}
      - {kind: hostage, at: [3.326, 1.262]}
      - {kind: criminal, at: [3.154, 0.928]}
