#pragma once

#include <ros/ros.h>

#include <memory>

#include "coder/camera/frame_source.h"

namespace coder {
namespace bridge {

/// The camera node's ROS side: publishes <name>/image_raw (rgb8, square) and
/// <name>/camera_info from one FrameSource at its configured rate, and logs
/// each change of the device's state (opened, lost, reopening).
class CameraServer {
 public:
  /// Reads ~config (config/cameras.yaml), ~camera (the entry to run) and
  /// the overrides ~device and ~rate. @throws ConfigError naming what is wrong.
  CameraServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void tick(const ros::WallTimerEvent& event);
  std::unique_ptr<camera::FrameSource> source_;
  int seen_messages_ = 0;
  std::vector<std::uint8_t> rgb_;
  ros::Publisher image_pub_, info_pub_;
  ros::WallTimer timer_;
};

}  // namespace bridge
}  // namespace coder
