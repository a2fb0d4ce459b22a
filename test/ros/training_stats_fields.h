#pragma once

// The phase rules of coder/TrainingStats (msg/TrainingStats.msg) as one list
// of fields, shared by the message test and the train-graph rostest so that a
// field added to the message is checked in both by adding it here once.

#include <coder/TrainingStats.h>

#include <cmath>
#include <initializer_list>

namespace coder {
namespace stats_fields {

/// @return whether `holds` is true of every SAC field of `s` (critic_loss,
/// actor_loss, alpha, entropy, policy_entropy, mean_q, max_target).
template <typename Predicate>
bool allSac(const TrainingStats& s, Predicate holds) {
  for (const float v : {s.critic_loss, s.actor_loss, s.alpha, s.entropy, s.policy_entropy, s.mean_q,
                        s.max_target}) {
    if (!holds(v)) {
      return false;
    }
  }
  return true;
}

/// @return whether `holds` is true of both contrastive fields of `s`.
template <typename Predicate>
bool allContrastive(const TrainingStats& s, Predicate holds) {
  return holds(s.contrastive_loss) && holds(s.contrastive_accuracy);
}

inline bool isNan(float v) { return std::isnan(v); }
inline bool isFinite(float v) { return std::isfinite(v); }

/// A metric the phase does not measure reads NaN (the message's contract).
inline bool sacAllNan(const TrainingStats& s) { return allSac(s, isNan); }
inline bool sacAllFinite(const TrainingStats& s) { return allSac(s, isFinite); }
inline bool contrastiveAllNan(const TrainingStats& s) { return allContrastive(s, isNan); }
inline bool contrastiveAllFinite(const TrainingStats& s) { return allContrastive(s, isFinite); }

}  // namespace stats_fields
}  // namespace coder
