// The robot's description: what it is, independent of any world it runs in.
//
// Body and motors (differential drive: two wheels on one axle, a first-order
// motor lag), footprint, the camera's mount, image and colour-tracking set-up, the five LED-LDR line
// sensors, the fixed forward gun, and what the robot is told about the course
// (the size of the cylinders it hunts, the wall height). The same description
// serves the simulator (src/sim/ builds the body and sensors from it and adds
// noise and slip) and the real robot (src/control/ plans with it). Read and
// written by config/robot_file.h (`robot.yaml`, docs/robot.md); every field's
// range, unit and meaning are in config/robot_schema.cpp, written once.
// The camera's intrinsics and lens distortion are optional (0: an ideal
// pinhole from the field of view; robot/lens.h resolves them).
// Units: metres, seconds, degrees where the name says _deg.
#pragma once

#include <string>

namespace robocop::robot {

struct CameraParams {
  int width_px = 320;
  int height_px = 240;
  double hfov_deg = 60.0;
  double height_m = 0.15;              // optical centre above the floor
  double tilt_deg = 15.0;              // pitched down from horizontal
  double forward_m = 0.08;             // ahead of the robot's axle centre
  double rate_hz = 30.0;
  bool stereo = false;
  double baseline_m = 0.06;
  // Intrinsics (robot/lens.h): 0 derives them as a pinhole with square
  // pixels centred on the image, fx from hfov_deg. The principal point is in
  // OpenCV's convention (pixel centres at whole numbers).
  double fx_px = 0.0;                  // focal length in columns; 0: from hfov_deg
  double fy_px = 0.0;                  // focal length in rows; 0: equal to fx
  double cx_px = 0.0;                  // principal point column; 0: the image centre
  double cy_px = 0.0;                  // principal point row; 0: the image centre
  // Lens distortion, OpenCV's five coefficients (robot/lens.h); 0: none.
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
  // Colour set-up. The response is how the camera encodes light into levels
  // (every webcam: sRGB); vision undoes it before classifying colours, and the
  // simulator encodes with it. Automatic exposure, gain and white balance move
  // the colours under fixed thresholds as the scene changes, so both are off
  // by default; the simulator models them (with their lag) when on, and
  // `robocop run` sets them on a real camera and reports what it took. -1
  // leaves a real camera's value as it has it.
  bool srgb = false;                   // the sRGB curve (webcams); false: the power law `gamma`
  double gamma = 1.0;                  // with srgb false: level = linear^(1/gamma); 1: a linear sensor
  bool auto_exposure = false;
  double exposure = -1.0;              // backend units (V4L2: 100 us steps), used with auto_exposure off
  double gain = -1.0;                  // backend units
  bool auto_white_balance = false;
  double white_balance_k = -1.0;       // colour temperature [K], used with auto_white_balance off
  double exposure_lag_s = 0.5;         // simulator: time constant of auto exposure's adjustment [s]
  double white_balance_lag_s = 1.0;    // simulator: time constant of auto white balance [s]
  int jpeg_quality = 0;                // simulator: frames arrive JPEG-compressed at this quality (MJPEG); 0: raw
  double exposure_time_s = 0.0;        // simulator: shutter time, for motion blur while turning [s]; 0: none
};

struct LineSensorParams {
  int count = 5;                       // fixed at 5 by the firmware
  double spacing_m = 0.015;
  double forward_m = 0.09;             // ahead of the axle centre
  double spot_radius_m = 0.006;
  double noise = 12.0;                 // sigma [ADC counts] (simulator)
  double white_reading = 900.0;        // reading over the white line
  double dark_reading = 120.0;         // reading over the dark floor
};

struct ShooterParams {
  int magazine = 20;
  double range_m = 2.5;
  double dispersion_deg = 0.4;         // sigma of the aim error, truncated at 3 sigma
  double cooldown_s = 0.5;
  double muzzle_forward_m = 0.10;
  double muzzle_height_m = 0.12;
};

// What the robot is told about the course: the competition's rules, not
// something it measures. Vision ranges a cylinder by its known size.
struct CourseSpec {
  double target_diameter_m = 0.10;
  double target_height_m = 0.25;
  double wall_height_m = 0.30;
};

struct RobotDescription {
  std::string name = "robocop";
  double wheel_radius_m = 0.035;
  double wheel_separation_m = 0.16;
  double max_wheel_speed_radps = 12.0;
  double motor_time_constant_s = 0.08; // first-order lag of wheel speed
  double slip_noise = 0.0;             // relative sigma of wheel-speed slip per tick (simulator)
  double length_m = 0.20;
  double width_m = 0.20;
  double tackle_speed_mps = 0.15;      // a cylinder touched faster than this falls over
  CameraParams camera;
  LineSensorParams line_sensors;
  ShooterParams shooter;
  CourseSpec course;
};

}  // namespace robocop::robot
