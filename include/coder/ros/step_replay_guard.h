#pragma once

#include <coder/Step.h>

#include <cstdint>

namespace coder {
namespace bridge {

/// Makes xarm/step safe to retry: a request that repeats the nonzero
/// sequence number of the previous one (a client that lost the reply and
/// called again) is answered with the previous reply instead of moving the
/// arm a second time. Not thread-safe: use it under the lock that serialises
/// steps.
class StepReplayGuard {
 public:
  /// @returns true and fills `res` when `req` repeats the last step.
  bool answerRepeat(const coder::Step::Request& req, coder::Step::Response* res) const {
    if (req.sequence == 0 || req.sequence != last_sequence_) {
      return false;
    }
    *res = last_response_;
    return true;
  }
  void remember(const coder::Step::Request& req, const coder::Step::Response& res) {
    last_sequence_ = req.sequence;
    last_response_ = res;
  }

 private:
  std::uint64_t last_sequence_ = 0;
  coder::Step::Response last_response_;
};

}  // namespace bridge
}  // namespace coder
