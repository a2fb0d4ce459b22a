#pragma once

#include <cstddef>
#include <string>

#include "coder/replay/replay_buffer.h"

namespace coder {
namespace bridge {

/// Demonstrations as a rosbag of coder/Transition messages on
/// replay/demo_transitions: `rosbag play` of such a bag fills a running
/// replay_buffer node, and import() fills a buffer directly.
class DemoBag {
 public:
  static constexpr const char* kTopic = "/replay/demo_transitions";

  /// Writes every demo transition of `buffer`, in order. @return the count.
  /// @throws Error naming the bag file when it cannot be written.
  static std::size_t exportDemos(const replay::ReplayBuffer& buffer, const std::string& bag);

  /// Reads the demo transitions of a bag into `buffer`, one episode per
  /// insert; an episode whose id the buffer already holds takes the next
  /// free id (freshEpisodeId), so imported demos never merge with stored
  /// episodes. @return the count. @throws Error naming the bag and message
  /// for an unreadable bag or an invalid transition (nothing of that episode
  /// is stored).
  static std::size_t importDemos(const std::string& bag, replay::ReplayBuffer* buffer);

  /// The id an arriving episode `id` is stored under in a buffer whose
  /// largest id is `stored_max`: its own when above, else stored_max + 1.
  static std::uint32_t freshEpisodeId(std::uint32_t id, std::uint32_t stored_max) {
    return id > stored_max ? id : stored_max + 1;
  }
};

}  // namespace bridge
}  // namespace coder
