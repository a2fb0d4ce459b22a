#include "coder/xarm/controller_error.h"

namespace coder {
namespace xarm {

std::string ControllerError::name(int code) {
  switch (code) {
    case 0:
      return "no error";
    case 1:
    case 2:
    case 3:
      return "emergency stop (" + std::to_string(code) + ")";
    case 21:
      return "kinematic error";
    case 22:
      return "self-collision";
    case 23:
      return "joint limit";
    case 24:
      return "speed limit";
    case 31:
      return "collision";
    case 35:
      return "safety boundary";
    case 40:
      return "no IK solution";
    default:
      break;
  }
  if (code >= 10 && code <= 17) {
    return "servo error (" + std::to_string(code) + ")";
  }
  return "controller error " + std::to_string(code);
}

ControllerError::ControllerError(int code, const std::string& context)
    : Error("xarm controller error " + std::to_string(code) + " (" + name(code) + ")" +
            (context.empty() ? "" : ": " + context)),
      code_(code) {}

}  // namespace xarm
}  // namespace coder
