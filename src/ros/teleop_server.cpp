#include "coder/ros/teleop_server.h"

#include <ros/package.h>
#include <sensor_msgs/Joy.h>

#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/TeleopCommand.h>

#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

namespace {

teleop::TeleopMapping loadMapping(const ros::NodeHandle& private_nh) {
  std::string path;
  private_nh.param<std::string>("config", path,
                                ros::package::getPath("coder") + "/config/joystick/xbox.yaml");
  teleop::TeleopMapping m = teleop::TeleopMapping::load(path);
  private_nh.getParam("device", m.device);
  return m;
}

}  // namespace

TeleopServer::TeleopServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : mapping_(loadMapping(private_nh)), state_(mapping_.deadzone), teleop_(mapping_), nh_(nh) {
  private_nh.param("drive_arm", drive_arm_, true);
  device_ = std::make_unique<teleop::JoystickDevice>(mapping_.device, mapping_.reconnect_period);
  joy_pub_ = nh.advertise<sensor_msgs::Joy>("joy", 10);
  command_pub_ = nh.advertise<coder::TeleopCommand>("teleop/command", 10);
  read_timer_ = nh.createWallTimer(ros::WallDuration(0.01), &TeleopServer::readDevice, this);
  act_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / mapping_.rate), &TeleopServer::act, this);
  ROS_INFO_STREAM("teleop: " << mapping_.device << ", deadman button " << mapping_.deadman_button
                             << ", " << mapping_.rate << " Hz"
                             << (drive_arm_ ? ", driving xarm/step" : ""));
}

void TeleopServer::readDevice(const ros::WallTimerEvent&) {
  const auto events = device_->poll(0.0);
  if (device_->messageCount() != seen_messages_) {
    seen_messages_ = device_->messageCount();
    if (device_->isOpen()) {
      ROS_INFO_STREAM(device_->lastMessage());
    } else {
      ROS_WARN_STREAM(device_->lastMessage());
    }
  }
  if (events.empty()) {
    return;
  }
  for (const auto& e : events) {
    state_.apply(e);
  }
  sensor_msgs::Joy joy;
  joy.header.stamp = ros::Time::now();
  for (std::size_t i = 0; i < state_.axisCount(); ++i) {
    joy.axes.push_back(static_cast<float>(state_.axis(i)));
  }
  for (std::size_t i = 0; i < state_.buttonCount(); ++i) {
    joy.buttons.push_back(state_.button(i) ? 1 : 0);
  }
  joy_pub_.publish(joy);
}

void TeleopServer::publishCommand(const teleop::TeleopOutput& out) {
  coder::TeleopCommand cmd;
  cmd.header.stamp = ros::Time::now();
  cmd.deadman = out.deadman;
  cmd.action = toMsg(out.action);
  cmd.start = out.start;
  cmd.end = out.end;
  cmd.success = out.success;
  cmd.reset = out.reset;
  command_pub_.publish(cmd);
}

void TeleopServer::act(const ros::WallTimerEvent&) {
  const teleop::TeleopOutput out = teleop_.update(state_);
  if (out.send || out.start || out.end || out.success || out.reset) {
    publishCommand(out);
  }
  if (!drive_arm_) {
    return;
  }
  if (out.reset) {
    coder::Reset reset;
    reset.request.seed = -1;
    try {
      reset_.call(&reset);
      if (!reset.response.ok) {
        ROS_WARN_STREAM("teleop: xarm/reset refused: " << reset.response.message);
      }
    } catch (const Error& e) {
      ROS_WARN_STREAM("teleop: " << e.what());
    }
  }
  if (out.send) {
    coder::Step step;
    step.request.action = toMsg(out.action);
    try {
      step_.call(&step);
      if (!step.response.ok) {
        ROS_WARN_STREAM_THROTTLE(1.0, "teleop: xarm/step refused: " << step.response.message);
      }
    } catch (const Error& e) {
      ROS_WARN_STREAM_THROTTLE(5.0, "teleop: " << e.what());
    }
  }
}

}  // namespace bridge
}  // namespace coder
