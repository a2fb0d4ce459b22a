#include "coder/sim/sim_config.h"

#include <vector>

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace sim {

namespace {

template <std::size_t N>
void readArray(const core::YamlReader& r, const std::string& key, std::array<double, N>* out,
               double min, double max) {
  std::vector<double> v(out->begin(), out->end());
  r.read(key, &v, N, min, max);
  std::copy(v.begin(), v.end(), out->begin());
}

void requireOrdered(const core::YamlReader& r, const std::string& key, double lo, double hi) {
  if (lo > hi) {
    throw ConfigError(r.describe(key) + ": the first value must not exceed the second");
  }
}

}  // namespace

SimConfig SimConfig::load(const std::string& path) {
  const auto r = core::YamlReader::fromFile(path);
  SimConfig c;
  r.read("urdf", &c.urdf);
  r.read("timestep", &c.timestep, 1e-4, 0.05);
  r.read("substeps", &c.substeps, 1, 1000);
  r.read("step_size", &c.step_size, 1e-3, 0.2);
  readArray(r, "box_min", &c.box_min, -2.0, 2.0);
  readArray(r, "box_max", &c.box_max, -2.0, 2.0);
  readArray(r, "home", &c.home, -2.0, 2.0);
  r.read("finger_open", &c.finger_open, 0.001, 0.1);
  r.read("image_size", &c.image_size, 16, 1024);
  r.read("shoulder_fovy", &c.shoulder_fovy, 1.0, 170.0);
  r.read("gripper_fovy", &c.gripper_fovy, 1.0, 170.0);
  r.read("shadows", &c.shadows);
  r.read("terminate_on_success", &c.terminate_on_success);
  r.finish();
  for (int i = 0; i < 3; ++i) {
    if (c.box_min[i] >= c.box_max[i]) {
      throw ConfigError(r.describe("box_min") + ": must be below box_max on every axis");
    }
    if (c.home[i] < c.box_min[i] || c.home[i] > c.box_max[i]) {
      throw ConfigError(r.describe("home") + ": must lie inside the workspace box");
    }
  }
  return c;
}

TaskConfig TaskConfig::load(const std::string& path) {
  const auto r = core::YamlReader::fromFile(path);
  TaskConfig c;
  r.read("episode_length", &c.episode_length, 1, 100000);
  r.read("threshold", &c.threshold, 0.0, 10.0);
  readArray(r, "object_x", &c.object_x, -2.0, 2.0);
  readArray(r, "object_y", &c.object_y, -2.0, 2.0);
  readArray(r, "goal_x", &c.goal_x, -2.0, 2.0);
  readArray(r, "goal_y", &c.goal_y, -2.0, 2.0);
  r.read("grasp_hold_steps", &c.grasp_hold_steps, 0, 20);
  r.finish();
  requireOrdered(r, "object_x", c.object_x[0], c.object_x[1]);
  requireOrdered(r, "object_y", c.object_y[0], c.object_y[1]);
  requireOrdered(r, "goal_x", c.goal_x[0], c.goal_x[1]);
  requireOrdered(r, "goal_y", c.goal_y[0], c.goal_y[1]);
  return c;
}

}  // namespace sim
}  // namespace coder
