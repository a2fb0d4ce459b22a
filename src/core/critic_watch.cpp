#include "coder/core/critic_watch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coder/core/error.h"

namespace coder {
namespace core {

CriticWatch::CriticWatch(int window, double loss_limit) : loss_limit_(loss_limit) {
  if (window < 1) {
    throw InvalidInput("critic watch window: " + std::to_string(window) +
                       " updates, expected at least 1");
  }
  if (!(loss_limit >= 0.0) || !std::isfinite(loss_limit)) {
    throw InvalidInput("critic loss limit: " + std::to_string(loss_limit) +
                       ", expected a finite number >= 0 (0 disables the watch)");
  }
  losses_.assign(static_cast<std::size_t>(window), 0.0);
}

double CriticWatch::windowMean() const {
  if (filled_ == 0) {
    return 0.0;
  }
  // Summed afresh (a window of doubles is nothing beside an update), so no
  // running sum can drift.
  double sum = 0.0;
  for (std::size_t i = 0; i < filled_; ++i) {
    sum += losses_[i];
  }
  return sum / static_cast<double>(filled_);
}

std::string CriticWatch::add(std::int64_t updates, double critic_loss) {
  if (!std::isfinite(critic_loss)) {
    return "";
  }
  losses_[next_] = critic_loss;
  next_ = (next_ + 1) % losses_.size();
  filled_ = std::min(filled_ + 1, losses_.size());

  // Only a full window counts: the first updates after the demos are noisy.
  if (loss_limit_ == 0.0 || filled_ < losses_.size()) {
    return "";
  }
  const double mean = windowMean();
  if (alarmed_) {
    if (mean < 0.5 * loss_limit_) {
      alarmed_ = false;
    }
    return "";
  }
  if (mean <= loss_limit_) {
    return "";
  }
  alarmed_ = true;
  if (first_alarm_update_ < 0) {
    first_alarm_update_ = updates;
  }
  char text[400];
  std::snprintf(text, sizeof(text),
                "critic loss has averaged %.3g over the last %zu updates (to update %lld), above "
                "sac.critic_loss_alarm %.3g: the critic is likely diverging, its values running "
                "away from the returns; a smaller sac.critic_lr or sac.critic_tau may keep it "
                "stable (docs/RESULTS.md, \"Why seed 1 stayed low\")",
                mean, losses_.size(), static_cast<long long>(updates), loss_limit_);
  return text;
}

}  // namespace core
}  // namespace coder
