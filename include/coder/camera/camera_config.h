#pragma once

#include <array>
#include <string>
#include <vector>

namespace coder {
namespace camera {

/// One camera of config/cameras.yaml.
struct CameraConfig {
  std::string name;        ///< topic namespace: <name>/image_raw, <name>/camera_info
  std::string device;      ///< /dev/videoN, a V4L2 index ("0"), a video file or a URL
  std::string frame_id;    ///< optical frame of the images
  int capture_width = 0;   ///< [px] requested from the device, 0 = its default
  int capture_height = 0;  ///< [px]
  double rate = 30.0;      ///< [Hz] published frames
  /// [px] x, y, width, height of the region kept from each frame, cut before
  /// resizing (the paper crops, then downsamples); width 0 = the centred
  /// largest square.
  std::array<int, 4> crop{{0, 0, 0, 0}};
  int image_size = 100;           ///< [px] side of the published square image
  bool loop = true;               ///< video files restart at their end
  double reconnect_period = 1.0;  ///< [s] between attempts to reopen a lost device
  double fovy = 60.0;  ///< [deg] vertical field of view of the published image, for camera_info

  /// Every camera in `path`. @throws ConfigError naming the file and key.
  static std::vector<CameraConfig> loadAll(const std::string& path);
  /// The camera called `name`. @throws ConfigError listing the names there are.
  static CameraConfig load(const std::string& path, const std::string& name);
};

}  // namespace camera
}  // namespace coder
