#include "coder/ros/conversions.h"

#include <ros/time.h>

#include <cmath>

#include "coder/core/error.h"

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

coder::TrainingStats trainingStats(const std::string& phase, std::uint64_t updates,
                                   std::uint64_t env_steps, const core::Metrics& metrics) {
  const bool pretraining = phase == "pretraining";
  const bool training = phase == "training";
  if (!pretraining && !training && phase != "waiting_for_demos") {
    throw InvalidInput("learner stats: phase '" + phase +
                       "' is not waiting_for_demos, pretraining or training");
  }
  const auto take = [&](bool measured, const char* key) {
    return measured ? static_cast<float>(core::metric(metrics, key)) : NAN;
  };
  coder::TrainingStats s;
  s.header.stamp = ros::Time::now();
  s.phase = phase;
  s.updates = updates;
  s.env_steps = env_steps;
  s.critic_loss = take(training, "critic_loss");
  s.actor_loss = take(training, "actor_loss");
  s.alpha = take(training, "alpha");
  s.entropy = take(training, "entropy");
  s.policy_entropy = take(training, "policy_entropy");
  s.mean_q = take(training, "mean_q");
  s.max_target = take(training, "max_target");
  s.actor_bc_share = take(training, "actor_bc_share");
  s.contrastive_loss = take(pretraining, "contrastive_loss");
  s.contrastive_accuracy = take(pretraining, "contrastive_accuracy");
  s.updates_per_second = NAN;
  return s;
}

}  // namespace bridge
}  // namespace coder
