#include "config/robot_file.h"

#include "common/errors.h"
#include "config/atomic_file.h"
#include "config/robot_schema.h"

namespace robocop::config {

namespace {

const char* kHint = "a YAML map starting with 'robocop_robot: 1' (docs/robot.md)";

robot::RobotDescription read_robot(Ctx& c, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull())
    throw InputError(c.source + (c.blank ? ": the file is empty" : ": the file holds no YAML value") + ", expected " +
                     kHint);
  if (!root.IsMap()) fail(c, root.Mark(), "", std::string("expected ") + kHint + ", got " + describe(root));
  const MapView m(c, root, "", body_section_keys({"robocop_robot", "name", "camera", "course"}));
  check_version(m, "robocop_robot", kRobotFormatVersion);
  robot::RobotDescription r;
  if (const YAML::Node* n = m.find("name")) r.name = read_string(c, *n, "name");
  read_body(m, r);
  if (const YAML::Node* n = m.find("camera")) read_camera(c, *n, "camera", r.camera);
  if (const YAML::Node* n = m.find("course")) read_course(c, *n, "course", r.course);
  return r;
}

}  // namespace

std::optional<Issue> find_robot_issue(const robot::RobotDescription& r) {
  if (auto i = check_body(r, "")) return i;
  if (auto i = check_camera(r.camera, "camera")) return i;
  return check_course(r.course, "course");
}

robot::RobotDescription parse_robot_yaml(const std::string& text, const std::string& source_name) {
  if (text.size() > kMaxRobotFileBytes)
    throw InputError(source_name + ": " + std::to_string(text.size()) + " bytes, expected a robot file of at most " +
                     std::to_string(kMaxRobotFileBytes));
  Document d = load_document(text, source_name, "robot", kHint);
  robot::RobotDescription r;
  try {
    r = read_robot(d.ctx, d.root);
  } catch (const YAML::Exception& e) {  // should not happen; keep it an input error with a position
    throw InputError(where(source_name, e.mark) + ": " + e.msg);
  }
  if (const auto issue = find_robot_issue(r))
    throw InputError(where(source_name, mark_for(d.ctx, issue->path)) + ": " + issue->path + ": " + issue->message);
  return r;
}

robot::RobotDescription load_robot_file(const std::string& path) {
  return parse_robot_yaml(read_text_file(path, "robot", kMaxRobotFileBytes), path);
}

std::string robot_to_yaml(const robot::RobotDescription& r) {
  std::string o = "# robocop robot description (format reference: docs/robot.md). Units: m, s, deg.\n";
  o += "robocop_robot: " + std::to_string(kRobotFormatVersion) + "\n";
  o += "name: " + quoted(r.name) + "\n";
  o += write_body(0, r);
  o += "camera:\n" + write_fields(2, r.camera, camera_fields());
  o += "course:  # what the robot is told of the course (the rules)\n" + write_fields(2, r.course, course_fields());
  return o;
}

void save_robot_file(const robot::RobotDescription& robot, const std::string& path) {
  write_file_atomically(path, robot_to_yaml(robot));
}

std::string robot_keys_markdown() {
  const robot::RobotDescription d;
  return "### Top level\n\n" + keys_table(d, robot_body_fields()) + "\n### `camera`\n\n" +
         keys_table(d.camera, camera_fields()) + "\n### `line_sensors`\n\n" +
         keys_table(d.line_sensors, line_sensor_fields()) + "\n### `shooter`\n\n" +
         keys_table(d.shooter, shooter_fields()) + "\n### `course`\n\n" + keys_table(d.course, course_fields());
}

}  // namespace robocop::config
