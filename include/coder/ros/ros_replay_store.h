#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

#include "coder/core/transition_store.h"

namespace coder {
namespace bridge {

/// Blocks until every named service exists, logging while it waits.
/// @throws Error after `timeout_s` or when ROS shuts down.
void waitForNamedServices(const std::vector<std::string>& names, double timeout_s);

/// The replay_buffer node as the loop's TransitionStore. insert() retries
/// (with backoff, saying so) until the node acknowledges, so a restarted
/// replay buffer loses nothing an actor produced; an invalid transition is
/// an error, not a retry.
class RosReplayStore : public core::TransitionStore {
 public:
  explicit RosReplayStore(double retry_limit_s = 600.0) : retry_limit_s_(retry_limit_s) {}

  /// Blocks until the replay_buffer node's services are up (logging while it
  /// waits). @throws Error after `timeout_s`.
  static void waitForServices(double timeout_s);

  std::size_t insert(const std::vector<core::Transition>& transitions) override;
  core::Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const override;
  core::Batch sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const override;
  std::uint64_t demoEpisodes() const override;
  std::uint64_t demoTransitions() const override;
  std::uint64_t size() const override;
  /// Transitions acknowledged by the buffer since it was created.
  std::uint64_t insertedTotal() const;

 private:
  double retry_limit_s_;
};

}  // namespace bridge
}  // namespace coder
