#pragma once

#include <coder/Action.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/Header.h>

#include "coder/core/action.h"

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

}  // namespace bridge
}  // namespace coder
