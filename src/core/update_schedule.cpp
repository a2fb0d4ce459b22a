#include "coder/core/update_schedule.h"

#include <string>

#include "coder/core/error.h"

namespace coder {
namespace core {

UpdateSchedule::UpdateSchedule(double updates_per_step, std::uint64_t min_transitions)
    : updates_per_step_(updates_per_step), min_transitions_(min_transitions) {
  if (!(updates_per_step >= 0.0)) {
    throw InvalidInput("updates_per_step: " + std::to_string(updates_per_step) +
                       ", expected a number >= 0");
  }
}

int UpdateSchedule::onStep(std::uint64_t stored_transitions) {
  if (stored_transitions < min_transitions_) {
    return 0;
  }
  credit_ += updates_per_step_;
  const int due = static_cast<int>(credit_);
  credit_ -= due;
  return due;
}

}  // namespace core
}  // namespace coder
