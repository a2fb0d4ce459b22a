#include "coder/ros/camera_server.h"

#include <ros/package.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

CameraServer::CameraServer(ros::NodeHandle nh, ros::NodeHandle private_nh) {
  std::string path;
  private_nh.param<std::string>("config", path,
                                ros::package::getPath("coder") + "/config/cameras.yaml");
  std::string name;
  if (!private_nh.getParam("camera", name)) {
    throw ConfigError("parameter " + private_nh.resolveName("camera") +
                      " is required: the entry of " + path +
                      " to run (for example camera_shoulder)");
  }
  camera::CameraConfig config = camera::CameraConfig::load(path, name);
  private_nh.getParam("device", config.device);
  private_nh.getParam("rate", config.rate);
  if (!(config.rate > 0.0 && config.rate <= 1000.0)) {
    throw ConfigError("parameter " + private_nh.resolveName("rate") + ": must lie in (0, 1000] Hz");
  }
  source_ = std::make_unique<camera::FrameSource>(config);
  image_pub_ = nh.advertise<sensor_msgs::Image>(name + "/image_raw", 1);
  info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(name + "/camera_info", 1);
  timer_ = nh.createWallTimer(ros::WallDuration(1.0 / config.rate), &CameraServer::tick, this);
  ROS_INFO_STREAM("camera " << name << ": " << config.device << " -> " << name << "/image_raw, "
                            << config.image_size << " px at " << config.rate << " Hz, frame "
                            << config.frame_id);
}

void CameraServer::tick(const ros::WallTimerEvent&) {
  camera::ReadResult r = camera::ReadResult::kReconnecting;
  try {
    r = source_->read(&rgb_);
  } catch (const Error& e) {
    ROS_ERROR_STREAM_THROTTLE(10.0, e.what());
    return;
  }
  if (source_->messageCount() != seen_messages_) {
    seen_messages_ = source_->messageCount();
    if (r == camera::ReadResult::kFrame) {
      ROS_INFO_STREAM(source_->lastMessage());
    } else {
      ROS_WARN_STREAM(source_->lastMessage());
    }
  }
  if (r == camera::ReadResult::kEnded) {
    timer_.stop();
    return;
  }
  if (r != camera::ReadResult::kFrame) {
    return;
  }
  const camera::CameraConfig& c = source_->config();
  sensor_msgs::Image img;
  img.header.stamp = ros::Time::now();
  img.header.frame_id = c.frame_id;
  img.height = img.width = static_cast<std::uint32_t>(c.image_size);
  img.encoding = "rgb8";
  img.step = static_cast<std::uint32_t>(3 * c.image_size);
  img.data = rgb_;
  info_pub_.publish(cameraInfo(c.image_size, c.fovy, img.header));
  image_pub_.publish(img);
}

}  // namespace bridge
}  // namespace coder
