#include "coder/teleop/teleop_mapping.h"

#include <vector>

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace teleop {

TeleopMapping TeleopMapping::load(const std::string& path) {
  const auto r = core::YamlReader::fromFile(path);
  TeleopMapping m;
  r.read("device", &m.device);
  r.read("deadzone", &m.deadzone, 0.0, 0.99);
  const auto axes = r.section("axes");
  const auto scales = r.section("scales");
  static const char* const kNames[] = {"dx", "dy", "dz"};
  for (int i = 0; i < 3; ++i) {
    axes.read(kNames[i], &m.axes[i], 0, 255);
    scales.read(kNames[i], &m.scales[i], -10.0, 10.0);
  }
  r.read("deadman_button", &m.deadman_button, 0, 255);
  r.read("gripper_close_button", &m.gripper_close_button, 0, 255);
  r.read("gripper_open_button", &m.gripper_open_button, 0, 255);
  r.read("start_button", &m.start_button, 0, 255);
  r.read("end_button", &m.end_button, 0, 255);
  r.read("success_button", &m.success_button, 0, 255);
  r.read("reset_button", &m.reset_button, 0, 255);
  r.read("rate", &m.rate, 0.1, 100.0);
  r.read("reconnect_period", &m.reconnect_period, 0.01, 600.0);
  r.finish();
  if (m.device.empty()) {
    throw ConfigError(r.describe("device") + ": required, for example /dev/input/js0");
  }
  return m;
}

}  // namespace teleop
}  // namespace coder
