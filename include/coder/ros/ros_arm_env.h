#pragma once

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "coder/core/env.h"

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
  /// True when the arm offers xarm/expert (the simulator's scripted expert).
  bool hasExpert() const override;
  core::Action expertAction() override;

 private:
  void onImage(int camera, const sensor_msgs::Image::ConstPtr& msg);
  void waitForImages(const ros::Time& after);

  ros::NodeHandle nh_;
  std::string task_;
  int episode_length_;
  int image_size_;
  double image_timeout_;
  int steps_ = 0;
  std::mutex mutex_;
  std::condition_variable images_changed_;
  sensor_msgs::Image::ConstPtr latest_[2];
  std::vector<std::uint8_t> obs_;
  ros::Subscriber shoulder_sub_, gripper_sub_;
};

}  // namespace bridge
}  // namespace coder
