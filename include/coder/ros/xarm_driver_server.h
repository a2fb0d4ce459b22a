#pragma once

#include <ros/ros.h>

#include <coder/ClearError.h>
#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/Stop.h>

#include <memory>
#include <mutex>
#include <string>

#include "coder/ros/step_replay_guard.h"
#include "coder/xarm/arm_driver.h"

namespace coder {
namespace bridge {

/// The xarm_driver node's ROS interface to a real xArm: the same services and
/// topics as xarm_sim (xarm/step, xarm/reset, xarm/stop, xarm/clear_error,
/// xarm/state, joint_states), so that the actor cannot tell them apart.
/// Services are served by several threads so that xarm/stop preempts a step.
class XarmDriverServer {
 public:
  /// Reads ~config (config/xarm.yaml) and the overrides ~robot_ip,
  /// ~step_size, ~speed, ~box_min, ~box_max, then connects.
  /// @throws ConfigError, ConnectionError or ControllerError saying why, so
  ///         that the node exits with the reason.
  XarmDriverServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  bool step(coder::Step::Request& req, coder::Step::Response& res);
  bool reset(coder::Reset::Request& req, coder::Reset::Response& res);
  bool stop(coder::Stop::Request& req, coder::Stop::Response& res);
  bool clearError(coder::ClearError::Request& req, coder::ClearError::Response& res);
  void publish(const ros::WallTimerEvent& event);
  coder::ArmState toMsg(const xarm::ArmStatus& status) const;

  std::unique_ptr<xarm::ArmDriver> driver_;
  std::string last_fault_;
  std::mutex step_mutex_;  // steps one at a time (xarm/stop is not serialised with them)
  StepReplayGuard repeats_;
  ros::Publisher state_pub_, joints_pub_;
  ros::ServiceServer step_srv_, reset_srv_, stop_srv_, clear_srv_;
  ros::WallTimer timer_;
};

}  // namespace bridge
}  // namespace coder
