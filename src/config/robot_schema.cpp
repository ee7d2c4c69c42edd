#include "config/robot_schema.h"

#include "robot/lens.h"
#include <utility>

namespace robocop::config {

namespace {

using robot::CameraParams;
using robot::CourseSpec;
using robot::LineSensorParams;
using robot::RobotDescription;
using robot::ShooterParams;

// The largest image the simulator renders and vision reads: full HD, which
// bounds the work per frame (a 4096 x 4096 camera took minutes a run).
constexpr int kMaxWidth_px = 1920;
constexpr int kMaxHeight_px = 1080;
// 1 rad/s drives the default wheels at 3.5 cm/s; slower robots cannot finish
// a room within any time limit the rules allow.
constexpr double kMinWheelSpeed_radps = 1.0;

const Field<RobotDescription> kBody[] = {
    {"wheel_radius_m", &RobotDescription::wheel_radius_m, positive(1.0), "m", "drive wheel radius"},
    {"wheel_separation_m", &RobotDescription::wheel_separation_m, positive(2.0), "m", "distance between the wheels' contact points"},
    {"max_wheel_speed_radps", &RobotDescription::max_wheel_speed_radps, closed(kMinWheelSpeed_radps, 1000.0), "rad/s",
     "wheel speed at full duty"},
    {"motor_time_constant_s", &RobotDescription::motor_time_constant_s, positive(10.0), "s", "first-order lag of wheel speed"},
    {"slip_noise", &RobotDescription::slip_noise, closed(0.0, 1.0), "", "simulator: relative sigma of wheel slip per tick"},
    {"length_m", &RobotDescription::length_m, positive(2.0), "m", "footprint along the heading"},
    {"width_m", &RobotDescription::width_m, positive(2.0), "m", "footprint across the heading"},
    {"tackle_speed_mps", &RobotDescription::tackle_speed_mps, positive(), "m/s", "a cylinder touched faster than this falls over"},
};

const Field<CameraParams> kCamera[] = {
    {"width_px", &CameraParams::width_px, closed(1, kMaxWidth_px), "px", "image width"},
    {"height_px", &CameraParams::height_px, closed(1, kMaxHeight_px), "px", "image height"},
    {"hfov_deg", &CameraParams::hfov_deg, open(0.0, 180.0), "deg", "horizontal field of view"},
    {"height_m", &CameraParams::height_m, positive(2.0), "m", "optical centre above the floor"},
    {"tilt_deg", &CameraParams::tilt_deg, open(-90.0, 90.0), "deg", "pitched down from horizontal"},
    {"forward_m", &CameraParams::forward_m, closed(-1.0, 1.0), "m", "ahead of the axle centre"},
    {"rate_hz", &CameraParams::rate_hz, positive(1000.0), "Hz", "frame rate"},
    {"stereo", &CameraParams::stereo, {}, "", "a left/right pair"},
    {"baseline_m", &CameraParams::baseline_m, positive(1.0), "m", "distance between the eyes of a stereo pair"},
    {"fx_px", &CameraParams::fx_px, closed(0.0, 100000.0), "px", "focal length in columns; 0: from hfov_deg"},
    {"fy_px", &CameraParams::fy_px, closed(0.0, 100000.0), "px", "focal length in rows; 0: equal to fx"},
    {"cx_px", &CameraParams::cx_px, closed(0.0, double{kMaxWidth_px}), "px", "principal point column, pixel centres at whole numbers (OpenCV's); 0: the image centre"},
    {"cy_px", &CameraParams::cy_px, closed(0.0, double{kMaxHeight_px}), "px", "principal point row, as cx_px; 0: the image centre"},
    {"k1", &CameraParams::k1, closed(-100.0, 100.0), "", "lens distortion, radial, the r² term (OpenCV's k1); 0: none"},
    {"k2", &CameraParams::k2, closed(-100.0, 100.0), "", "lens distortion, radial, the r⁴ term (OpenCV's k2)"},
    {"p1", &CameraParams::p1, closed(-1.0, 1.0), "", "lens distortion, tangential (OpenCV's p1)"},
    {"p2", &CameraParams::p2, closed(-1.0, 1.0), "", "lens distortion, tangential (OpenCV's p2)"},
    {"k3", &CameraParams::k3, closed(-100.0, 100.0), "", "lens distortion, radial, the r⁶ term (OpenCV's k3)"},
    {"srgb", &CameraParams::srgb, {}, "", "the camera encodes sRGB (every webcam); false: the power law gamma"},
    {"gamma", &CameraParams::gamma, closed(1.0, 3.0), "", "with srgb false: level = linear^(1/gamma); 1 is a linear sensor"},
    {"auto_exposure", &CameraParams::auto_exposure, {}, "", "automatic exposure and gain (off: fixed colour thresholds hold); simulated with its lag"},
    {"exposure", &CameraParams::exposure, closed(-1.0, 1e6), "backend units", "real camera: exposure with auto_exposure off (V4L2: 100 us steps); -1 leaves it"},
    {"gain", &CameraParams::gain, closed(-1.0, 1e6), "backend units", "real camera: sensor gain; -1 leaves it"},
    {"auto_white_balance", &CameraParams::auto_white_balance, {}, "", "automatic (grey-world) white balance (off: fixed colour thresholds hold); simulated with its lag"},
    {"white_balance_k", &CameraParams::white_balance_k, closed(-1.0, 1e5), "K", "real camera: white balance with auto_white_balance off; -1 leaves it"},
    {"exposure_lag_s", &CameraParams::exposure_lag_s, closed(0.0, 60.0), "s", "simulator: time constant of auto exposure's adjustment"},
    {"white_balance_lag_s", &CameraParams::white_balance_lag_s, closed(0.0, 60.0), "s", "simulator: time constant of auto white balance"},
    {"jpeg_quality", &CameraParams::jpeg_quality, closed(0, 100), "", "simulator: frames arrive JPEG-compressed at this quality, as MJPEG webcams stream; 0: raw"},
    {"exposure_time_s", &CameraParams::exposure_time_s, closed(0.0, 1.0), "s", "simulator: shutter time, for motion blur while turning; 0: none"},
};

const Field<LineSensorParams> kLineSensors[] = {
    {"count", &LineSensorParams::count, closed(5, 5), "", "the firmware reads five sensors"},
    {"spacing_m", &LineSensorParams::spacing_m, positive(0.2), "m", "between neighbouring sensors"},
    {"forward_m", &LineSensorParams::forward_m, closed(-1.0, 1.0), "m", "ahead of the axle centre"},
    {"spot_radius_m", &LineSensorParams::spot_radius_m, positive(0.1), "m", "radius of the floor spot each LDR sees"},
    {"noise", &LineSensorParams::noise, at_least(0.0), "ADC counts", "simulator: sigma of a reading"},
    {"white_reading", &LineSensorParams::white_reading, closed(0.0, 1023.0), "ADC counts", "reading over the white line; more than dark_reading"},
    {"dark_reading", &LineSensorParams::dark_reading, closed(0.0, 1023.0), "ADC counts", "reading over the dark floor"},
};

const Field<ShooterParams> kShooter[] = {
    {"magazine", &ShooterParams::magazine, closed(0, 1000), "rounds", "projectiles loaded"},
    {"range_m", &ShooterParams::range_m, positive(100.0), "m", "farthest a projectile flies"},
    {"dispersion_deg", &ShooterParams::dispersion_deg, closed(0.0, 30.0), "deg", "sigma of the aim error, truncated at 3 sigma"},
    {"cooldown_s", &ShooterParams::cooldown_s, at_least(0.0), "s", "between two shots"},
    {"muzzle_forward_m", &ShooterParams::muzzle_forward_m, closed(-1.0, 1.0), "m", "muzzle ahead of the axle centre"},
    {"muzzle_height_m", &ShooterParams::muzzle_height_m, positive(2.0), "m", "muzzle above the floor"},
};

const Field<CourseSpec> kCourse[] = {
    {"target_diameter_m", &CourseSpec::target_diameter_m, positive(0.5), "m", "diameter of the cylinders (the rules)"},
    {"target_height_m", &CourseSpec::target_height_m, positive(2.0), "m", "height of the cylinders (the rules)"},
    {"wall_height_m", &CourseSpec::wall_height_m, positive(2.0), "m", "height of the walls (the rules)"},
};

}  // namespace

std::span<const Field<RobotDescription>> robot_body_fields() { return kBody; }
std::span<const Field<CameraParams>> camera_fields() { return kCamera; }
std::span<const Field<LineSensorParams>> line_sensor_fields() { return kLineSensors; }
std::span<const Field<ShooterParams>> shooter_fields() { return kShooter; }
std::span<const Field<CourseSpec>> course_fields() { return kCourse; }

std::vector<std::string> body_section_keys(std::vector<std::string> extra) {
  extra.insert(extra.begin(), {"line_sensors", "shooter"});
  return keys_of(robot_body_fields(), std::move(extra));
}

void read_body(const MapView& m, RobotDescription& r) {
  read_fields(m, r, robot_body_fields());
  if (const YAML::Node* ls = m.find("line_sensors")) {
    const MapView s(m.ctx(), *ls, m.path("line_sensors"), keys_of(line_sensor_fields()));
    read_fields(s, r.line_sensors, line_sensor_fields());
  }
  if (const YAML::Node* sh = m.find("shooter")) {
    const MapView s(m.ctx(), *sh, m.path("shooter"), keys_of(shooter_fields()));
    read_fields(s, r.shooter, shooter_fields());
  }
}

void read_camera(Ctx& c, const YAML::Node& n, const std::string& path, CameraParams& cam) {
  read_fields(MapView(c, n, path, keys_of(camera_fields())), cam, camera_fields());
}

void read_course(Ctx& c, const YAML::Node& n, const std::string& path, CourseSpec& course) {
  read_fields(MapView(c, n, path, keys_of(course_fields())), course, course_fields());
}

std::optional<Issue> check_camera(const CameraParams& cam, const std::string& camera) {
  if (auto i = check_fields(camera, cam, camera_fields())) return i;
  if (cam.cx_px >= cam.width_px)
    return Issue{join(camera, "cx_px"), "got " + num9(cam.cx_px) + ", expected less than width_px (" +
                                            std::to_string(cam.width_px) + ")"};
  if (cam.cy_px >= cam.height_px)
    return Issue{join(camera, "cy_px"), "got " + num9(cam.cy_px) + ", expected less than height_px (" +
                                            std::to_string(cam.height_px) + ")"};
  if (const auto why = robot::lens_issue(robot::lens_of(cam)))
    return Issue{join(camera, "k1"), *why + ", expected a lens model that rises across the image"};
  // A camera value is either left alone (-1) or set (>= 0); nothing between.
  const std::pair<const char*, double> settable[] = {
      {"exposure", cam.exposure}, {"gain", cam.gain}, {"white_balance_k", cam.white_balance_k}};
  for (const auto& [key, v] : settable)
    if (v != -1.0 && v < 0.0)
      return Issue{join(camera, key), "got " + num9(v) + ", expected -1 (leave as the camera has it) or a number >= 0"};
  return std::nullopt;
}

std::optional<Issue> check_body(const RobotDescription& r, const std::string& body) {
  if (auto i = check_fields(body, r, robot_body_fields())) return i;
  const LineSensorParams& s = r.line_sensors;
  if (auto i = check_fields(join(body, "line_sensors"), s, line_sensor_fields())) return i;
  if (!(s.white_reading > s.dark_reading))
    return Issue{join(body, "line_sensors.white_reading"),
                 "got " + num9(s.white_reading) + ", expected more than dark_reading (" + num9(s.dark_reading) + ")"};
  return check_fields(join(body, "shooter"), r.shooter, shooter_fields());
}

std::optional<Issue> check_course(const CourseSpec& c, const std::string& course) {
  return check_fields(course, c, course_fields());
}

std::string write_body(int indent, const RobotDescription& r, const RobotDescription* base) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  std::string out = write_fields(indent, r, robot_body_fields(), base);
  const std::string sensors = write_fields(indent + 2, r.line_sensors, line_sensor_fields(), base ? &base->line_sensors : nullptr);
  if (!sensors.empty()) out += pad + "line_sensors:\n" + sensors;
  const std::string shooter = write_fields(indent + 2, r.shooter, shooter_fields(), base ? &base->shooter : nullptr);
  if (!shooter.empty()) out += pad + "shooter:\n" + shooter;
  return out;
}

bool robots_equal(const RobotDescription& a, const RobotDescription& b) {
  return a.name == b.name && fields_equal(a, b, robot_body_fields()) && fields_equal(a.camera, b.camera, camera_fields()) &&
         fields_equal(a.line_sensors, b.line_sensors, line_sensor_fields()) &&
         fields_equal(a.shooter, b.shooter, shooter_fields()) && fields_equal(a.course, b.course, course_fields());
}

}  // namespace robocop::config
