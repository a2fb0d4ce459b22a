#include "coder/core/action.h"

#include <cmath>
#include <sstream>

#include "coder/core/error.h"

namespace coder {
namespace core {

const std::array<std::string, Action::kSize>& Action::fieldNames() {
  static const std::array<std::string, kSize> kNames = {"dx", "dy", "dz", "gripper"};
  return kNames;
}

Action Action::fromVector(const std::vector<float>& values) {
  if (values.size() != kSize) {
    std::ostringstream msg;
    msg << "action: expected " << kSize << " values (dx, dy, dz, gripper), got " << values.size();
    throw InvalidInput(msg.str());
  }
  Action action{values[0], values[1], values[2], values[3]};
  action.validate();
  return action;
}

void Action::validate() const {
  const auto values = toArray();
  for (std::size_t i = 0; i < kSize; ++i) {
    const float v = values[i];
    if (!std::isfinite(v)) {
      throw InvalidInput("action." + fieldNames()[i] + ": value is " +
                         (std::isnan(v) ? std::string("NaN") : std::string("infinite")) +
                         ", expected a finite number in [-1, 1]");
    }
    if (v < -1.0F || v > 1.0F) {
      std::ostringstream msg;
      msg << "action." << fieldNames()[i] << ": value " << v << " is outside [-1, 1]";
      throw InvalidInput(msg.str());
    }
  }
}

}  // namespace core
}  // namespace coder
