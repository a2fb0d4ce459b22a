#pragma once

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <coder/ArmState.h>
#include <coder/ClearError.h>
#include <coder/Expert.h>
#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/Stop.h>

#include <memory>
#include <mutex>
#include <string>

#include "coder/ros/step_replay_guard.h"
#include "coder/sim/xarm_sim.h"

namespace coder {
namespace bridge {

/// The xarm_sim node's ROS interface: the same arm services and state topics
/// as the real driver (xarm/step, xarm/reset, xarm/stop, xarm/clear_error,
/// xarm/state, joint_states), both camera streams with camera_info stamped
/// after each step, the task's success on xarm/success, the workspace box
/// and task target on xarm/markers (rviz), and xarm/expert.
class SimArmServer {
 public:
  /// Reads ~task, ~seed, ~package_root. @throws the simulator's errors
  /// (unknown task, missing model) so that the node exits saying why.
  SimArmServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  bool step(coder::Step::Request& req, coder::Step::Response& res);
  bool reset(coder::Reset::Request& req, coder::Reset::Response& res);
  bool stop(coder::Stop::Request& req, coder::Stop::Response& res);
  bool clearError(coder::ClearError::Request& req, coder::ClearError::Response& res);
  bool expert(coder::Expert::Request& req, coder::Expert::Response& res);

  coder::ArmState publishAll(bool success);
  sensor_msgs::Image image(const std::vector<std::uint8_t>& obs, int camera, const ros::Time& stamp,
                           const std::string& frame) const;

  std::string package_root_;
  std::string task_;
  std::int64_t next_seed_ = 0;
  std::unique_ptr<sim::XarmSim> sim_;
  bool stopped_ = false;
  StepReplayGuard repeats_;
  std::mutex mutex_;
  ros::Publisher state_pub_, joints_pub_, success_pub_, markers_pub_;
  ros::Publisher shoulder_pub_, shoulder_info_pub_, gripper_pub_, gripper_info_pub_;
  ros::ServiceServer step_srv_, reset_srv_, stop_srv_, clear_srv_, expert_srv_;
};

}  // namespace bridge
}  // namespace coder
