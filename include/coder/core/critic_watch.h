#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace coder {
namespace core {

/// Watches the critic's loss for the sustained growth of a diverging critic,
/// one whose values run away from the returns its policy gets. Over the
/// published runs (docs/RESULTS.md, "Why seed 1 stayed low") the loss
/// averaged over 1,000 updates stayed below 5 in every healthy run and
/// reached 97 in the one whose critic diverged.
class CriticWatch {
 public:
  /// @param window     [updates] the loss is averaged over; >= 1
  /// @param loss_limit mean loss above which the watch raises its alarm;
  ///                   0 disables it
  /// @throws InvalidInput naming the argument when either is out of range.
  CriticWatch(int window, double loss_limit);

  /// Adds one update's critic loss (non-finite losses are not averaged;
  /// the agent refuses to step on them anyway). Returns a warning the first
  /// time the window mean rises above the limit, and again only after it
  /// has fallen below half the limit in between; otherwise "".
  std::string add(std::int64_t updates, double critic_loss);

  /// Whether the alarm is raised now.
  bool alarmed() const { return alarmed_; }
  /// [updates] when the alarm was first raised; -1 if never.
  std::int64_t firstAlarmUpdate() const { return first_alarm_update_; }
  /// Mean of the last `window` finite losses (fewer before the window fills).
  double windowMean() const;

 private:
  std::vector<double> losses_;  // ring buffer of the window; [0, filled_) hold losses
  std::size_t next_ = 0;
  std::size_t filled_ = 0;
  double loss_limit_;
  bool alarmed_ = false;
  std::int64_t first_alarm_update_ = -1;
};

}  // namespace core
}  // namespace coder
