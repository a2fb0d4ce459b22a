#include "coder/camera/camera_config.h"

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace camera {

std::vector<CameraConfig> CameraConfig::loadAll(const std::string& path) {
  const auto root = core::YamlReader::fromFile(path);
  const auto cameras = root.section("cameras");
  std::vector<CameraConfig> out;
  for (const std::string& name : cameras.keys()) {
    const auto r = cameras.section(name);
    CameraConfig c;
    c.name = name;
    c.frame_id = name + "_optical_frame";
    r.read("device", &c.device);
    r.read("frame_id", &c.frame_id);
    r.read("capture_width", &c.capture_width, 0, 16384);
    r.read("capture_height", &c.capture_height, 0, 16384);
    r.read("rate", &c.rate, 0.1, 1000.0);
    std::vector<double> crop(c.crop.begin(), c.crop.end());
    r.read("crop", &crop, 4, 0.0, 16384.0);
    for (int i = 0; i < 4; ++i) {
      c.crop[i] = static_cast<int>(crop[i]);
    }
    if ((c.crop[2] == 0) != (c.crop[3] == 0)) {
      throw ConfigError(r.describe("crop") +
                        ": width and height are both 0 (centred square) or both set");
    }
    r.read("image_size", &c.image_size, 8, 4096);
    r.read("loop", &c.loop);
    r.read("reconnect_period", &c.reconnect_period, 0.01, 600.0);
    r.read("fovy", &c.fovy, 1.0, 179.0);
    if (c.device.empty()) {
      throw ConfigError(r.describe("device") +
                        ": required (/dev/videoN, an index, a file or a URL)");
    }
    out.push_back(c);
  }
  root.finish();
  if (out.empty()) {
    throw ConfigError(path + ": no camera under 'cameras'");
  }
  return out;
}

CameraConfig CameraConfig::load(const std::string& path, const std::string& name) {
  std::string names;
  for (const CameraConfig& c : loadAll(path)) {
    if (c.name == name) {
      return c;
    }
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw ConfigError(path + ": no camera '" + name + "'; the file has " + names);
}

}  // namespace camera
}  // namespace coder
