#include "coder/ros/conversions.h"

#include <cmath>

namespace coder {
namespace bridge {

coder::Action toMsg(const core::Action& action) {
  coder::Action msg;
  msg.dx = action.dx;
  msg.dy = action.dy;
  msg.dz = action.dz;
  msg.gripper = action.gripper;
  return msg;
}

core::Action fromMsg(const coder::Action& msg) {
  core::Action action{msg.dx, msg.dy, msg.dz, msg.gripper};
  action.validate();
  return action;
}

sensor_msgs::CameraInfo cameraInfo(int side, double fovy_deg, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = info.height = static_cast<std::uint32_t>(side);
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  const double f = 0.5 * side / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double c = 0.5 * side;
  info.K = {f, 0, c, 0, f, c, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {f, 0, c, 0, 0, f, c, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace bridge
}  // namespace coder
