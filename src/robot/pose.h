// Where the robot stands on the floor: position of its axle centre and heading.
//
// In the world frame (the simulator: x east, y north) or in the robot's own
// odometry frame (origin and heading 0 where it started); angles in radians,
// counter-clockwise from +x.
#pragma once

namespace robocop::robot {

struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

}  // namespace robocop::robot
