robocop_arena: 1
rooms: []
