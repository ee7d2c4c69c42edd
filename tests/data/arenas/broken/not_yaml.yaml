robocop_arena: 1
rooms: [ {origin: [0, 0]
