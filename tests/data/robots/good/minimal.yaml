# Only the required key: every other key takes the built-in robot's value.
robocop_robot: 1
