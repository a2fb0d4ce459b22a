#pragma once

#include <coder/Action.h>
#include <coder/TrainingStats.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/Header.h>

#include "coder/core/action.h"
#include "coder/core/metrics.h"

namespace coder {
namespace bridge {

/// Message form of an action.
coder::Action toMsg(const core::Action& action);

/// Core form of an action message. @throws InvalidInput naming the field when
/// a value is NaN/inf or outside [-1, 1].
core::Action fromMsg(const coder::Action& msg);

/// Calibration of an ideal square pinhole camera of `side` px with vertical
/// field of view `fovy_deg`, no distortion, stamped with `header`.
sensor_msgs::CameraInfo cameraInfo(int side, double fovy_deg, const std_msgs::Header& header);

/// A learner/stats message for `phase`, stamped now. Only the metrics the
/// phase measures are taken from `metrics`: none while "waiting_for_demos",
/// the contrastive loss and accuracy while "pretraining", the SAC ones
/// (critic_loss, actor_loss, alpha, entropy, policy_entropy, mean_q) while
/// "training". Every other metric, one missing from `metrics` and
/// updates_per_second read NaN. @throws InvalidInput for another phase.
coder::TrainingStats trainingStats(const std::string& phase, std::uint64_t updates,
                                   std::uint64_t env_steps, const core::Metrics& metrics);

}  // namespace bridge
}  // namespace coder
