#include "coder/xarm/driver_config.h"

#include <vector>

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace xarm {

namespace {

void readArray(const core::YamlReader& r, const std::string& key, std::array<double, 3>* out,
               double min, double max) {
  std::vector<double> v(out->begin(), out->end());
  r.read(key, &v, 3, min, max);
  std::copy(v.begin(), v.end(), out->begin());
}

}  // namespace

DriverConfig DriverConfig::load(const std::string& path) {
  const auto r = core::YamlReader::fromFile(path);
  DriverConfig c;
  r.read("robot_ip", &c.robot_ip);
  r.read("command_port", &c.command_port, 1, 65535);
  r.read("report_port", &c.report_port, 1, 65535);
  r.read("step_size", &c.step_size, 1e-4, 0.1);
  r.read("speed", &c.speed, 1e-3, 1.0);
  r.read("acceleration", &c.acceleration, 1e-3, 50.0);
  readArray(r, "box_min", &c.box_min, -1.0, 1.0);
  readArray(r, "box_max", &c.box_max, -1.0, 1.0);
  readArray(r, "home", &c.home, -1.0, 1.0);
  readArray(r, "orientation", &c.orientation, -7.0, 7.0);
  r.read("push_boundary", &c.push_boundary);
  r.read("boundary_margin", &c.boundary_margin, 0.0, 0.2);
  r.read("gripper_closed", &c.gripper_closed, 0, 850);
  r.read("gripper_open", &c.gripper_open, 0, 850);
  r.read("gripper_speed", &c.gripper_speed, 1, 5000);
  r.read("gripper_max_aperture", &c.gripper_max_aperture, 0.0, 0.2);
  r.read("connect_timeout", &c.connect_timeout, 0.01, 60.0);
  r.read("reply_timeout", &c.reply_timeout, 0.01, 60.0);
  r.read("motion_timeout", &c.motion_timeout, 0.1, 600.0);
  r.read("gripper_timeout", &c.gripper_timeout, 0.0, 60.0);
  r.read("watchdog_timeout", &c.watchdog_timeout, 0.02, 10.0);
  r.finish();
  c.validate(path);
  return c;
}

void DriverConfig::validate(const std::string& source) const {
  static const char* const kAxes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (box_min[i] >= box_max[i]) {
      throw ConfigError(source + ": box_min." + kAxes[i] + " (" + std::to_string(box_min[i]) +
                        ") must be below box_max." + kAxes[i] + " (" + std::to_string(box_max[i]) +
                        ")");
    }
    if (home[i] < box_min[i] || home[i] > box_max[i]) {
      throw ConfigError(source + ": home." + kAxes[i] + " (" + std::to_string(home[i]) +
                        ") lies outside the workspace box");
    }
  }
  if (gripper_closed == gripper_open) {
    throw ConfigError(source + ": gripper_closed and gripper_open must differ");
  }
  if (robot_ip.empty()) {
    throw ConfigError(source + ": robot_ip is empty");
  }
}

}  // namespace xarm
}  // namespace coder
