#include "coder/ros/conversions.h"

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

}  // namespace bridge
}  // namespace coder
