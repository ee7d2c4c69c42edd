robocop_robot: [1
