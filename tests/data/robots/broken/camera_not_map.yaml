robocop_robot: 1
camera: 5
