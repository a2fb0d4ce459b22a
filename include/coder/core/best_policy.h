#pragma once

#include <cstdint>
#include <string>

namespace coder {
namespace core {

/// Which of a run's policies is its best so far: the one with the highest
/// success rate in the periodic evaluations, which play their own scenes
/// (never the final evaluation's), so the final evaluation of the chosen
/// policy is a fair test of it. On a tie the later policy wins, so a run
/// keeps its final policy unless an earlier one did strictly better.
class BestPolicy {
 public:
  /// Offers the policy evaluated after training episode `episode`, at agent
  /// update `updates`, with `successes` of `episodes`. Returns true when it
  /// becomes the best (its rate at least the kept one's, or none is kept).
  /// @throws InvalidInput when episodes < 1, successes is outside
  ///         [0, episodes], or episode or updates is negative.
  bool offer(int episode, std::int64_t updates, int successes, int episodes);

  bool empty() const { return episode_ < 0; }
  int episode() const { return episode_; }           ///< -1 while empty
  std::int64_t updates() const { return updates_; }  ///< the agent's update count then
  int successes() const { return successes_; }
  int episodes() const { return episodes_; }

  /// "episode N\nupdates U\nsuccesses S\nepisodes E\n"; "" when empty.
  std::string toText() const;
  /// Reads toText(); "" gives an empty record.
  /// @throws Error naming `source` and the line that is missing or malformed.
  static BestPolicy fromText(const std::string& text, const std::string& source);

 private:
  int episode_ = -1;
  std::int64_t updates_ = 0;
  int successes_ = 0;
  int episodes_ = 0;
};

}  // namespace core
}  // namespace coder
