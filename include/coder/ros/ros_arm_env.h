#pragma once

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <coder/Expert.h>
#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/TeleopCommand.h>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "coder/core/env.h"
#include "coder/ros/service_link.h"

namespace coder {
namespace bridge {

/// The arm (xarm_sim or xarm_driver) and its two cameras as the learning
/// loop's Env: reset and step are the arm's services; the observation is the
/// first pair of camera images stamped after the step. The time limit is
/// counted here. Needs a spinner running for the image subscriptions.
class RosArmEnv : public core::Env {
 public:
  /// @param image_timeout [s] to wait for images after a step
  RosArmEnv(ros::NodeHandle nh, std::string task, int episode_length, int image_size,
            double image_timeout);

  void reset(std::uint64_t seed) override;
  /// @throws InvalidInput / Error with the arm's message when it refuses.
  core::StepResult step(const core::Action& action) override;
  const std::vector<std::uint8_t>& observation() override { return obs_; }
  int channels() const override { return 6; }
  int height() const override { return image_size_; }
  int width() const override { return image_size_; }
  /// True when the arm offers xarm/expert (the simulator's scripted expert)
  /// or demonstrations come from the joystick (useTeleop).
  bool hasExpert() const override;
  /// The scripted expert's action, or with teleop demonstrations the next
  /// action the operator gives with the deadman held (waits for it).
  core::Action expertAction() override;

  /// Real arm: `reward` takes the sparse reward from the operator's success
  /// press on teleop/command (reward 1 on every step from the press to the
  /// end of the episode) instead of the arm's step response, and each
  /// episode starts on the operator's Start press after the arm is home; `demos` makes
  /// the joystick the demonstrator.
  /// `interventions`: while the operator holds the deadman during an
  /// episode, their action replaces the policy's and the step is stored as a
  /// demonstration.
  void useTeleop(bool reward, bool demos, bool interventions = false);
  bool intervene(core::Action* action) override;

 private:
  void onImage(int camera, const sensor_msgs::Image::ConstPtr& msg);
  void onTeleop(const coder::TeleopCommand::ConstPtr& msg);
  void waitForImages(const ros::Time& after);
  // Waits on images_changed_ (holding `lock` on mutex_) until `ready()`,
  // logging `hint()` at once and then every `hint_every_s` [s].
  // @throws Error "shutting down while waiting for <what>" when ROS stops.
  void waitForOperator(std::unique_lock<std::mutex>* lock, const std::function<bool()>& ready,
                       const std::function<std::string()>& hint, double hint_every_s,
                       const std::string& what);

  ros::NodeHandle nh_;
  std::string task_;
  int episode_length_;
  int image_size_;
  double image_timeout_;
  int steps_ = 0;
  // A call that fails is retried for this long (the arm's node restarting).
  static constexpr double kRetryS = 30.0;  // [s]
  ServiceLink<coder::Reset> reset_link_{"xarm/reset", kRetryS};
  ServiceLink<coder::Step> step_link_{"xarm/step", kRetryS};
  ServiceLink<coder::Expert> expert_link_{"xarm/expert", kRetryS};
  std::uint64_t step_sequence_;  // of the last step; starts random so that a restarted actor's
                                 // first step cannot look like a repeat of its predecessor's
  std::mutex mutex_;
  std::condition_variable images_changed_;
  sensor_msgs::Image::ConstPtr latest_[2];
  std::vector<std::uint8_t> obs_;
  bool teleop_reward_ = false;
  bool teleop_demos_ = false;
  bool teleop_interventions_ = false;
  bool success_pressed_ = false;           // guarded by mutex_; cleared at reset
  coder::TeleopCommand::ConstPtr teleop_;  // newest command with the deadman held
  std::uint64_t teleop_count_ = 0;         // of such commands
  std::uint64_t teleop_used_ = 0;
  std::uint64_t start_presses_ = 0;  // Start button presses seen
  std::uint64_t start_used_ = 0;     // of them, those that started an episode or came during one
  ros::Subscriber shoulder_sub_, gripper_sub_, teleop_sub_;
};

}  // namespace bridge
}  // namespace coder
