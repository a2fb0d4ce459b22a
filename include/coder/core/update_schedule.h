#pragma once

#include <cstdint>

namespace coder {
namespace core {

/// The update-to-data ratio: how many learner updates each environment step
/// earns (fractional ratios carry over between steps).
class UpdateSchedule {
 public:
  /// @param updates_per_step >= 0
  /// @param min_transitions  no updates until the store holds this many
  UpdateSchedule(double updates_per_step, std::uint64_t min_transitions);

  /// Call once per stored environment step; returns the updates due now.
  int onStep(std::uint64_t stored_transitions);

  double credit() const { return credit_; }
  void setCredit(double credit) { credit_ = credit; }

 private:
  double updates_per_step_;
  std::uint64_t min_transitions_;
  double credit_ = 0.0;
};

}  // namespace core
}  // namespace coder
