robocop_arena: 1
name: "no rooms"
