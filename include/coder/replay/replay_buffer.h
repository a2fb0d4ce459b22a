#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <shared_mutex>
#include <string>
#include <vector>

#include "coder/core/batch.h"
#include "coder/core/transition.h"
#include "coder/core/transition_store.h"
#include "coder/replay/segment_log.h"

namespace coder {
namespace replay {

struct ReplayOptions {
  std::string directory;                  ///< holds the log segments; created if missing
  std::size_t capacity = 100000;          ///< [transitions]; only online ones are evicted
  double demo_fraction = 0.0;             ///< default share of demos per batch; 0 = uniform
  std::size_t segment_bytes = 64U << 20;  ///< [bytes] per segment file
  int channels = 6;                       ///< expected image layout of every transition
  int height = 100;                       ///< [px]
  int width = 100;                        ///< [px]
  /// When not 0, the transitions of every episode (demo or online) numbered
  /// this or higher are removed from the log as the buffer opens: a run
  /// resumed from a checkpoint gets the buffer as it stood there, whatever
  /// a crash after it left stored. They must be the newest records of their
  /// log (StorageError otherwise, with nothing removed).
  std::uint32_t cut_from_episode = 0;
};

struct ReplayCounts {
  std::uint64_t demo_transitions = 0;
  std::uint64_t online_transitions = 0;
  std::uint64_t demo_episodes = 0;
  std::uint64_t online_episodes = 0;
  std::uint64_t capacity = 0;
  std::uint64_t disk_bytes = 0;
  std::uint64_t inserted_total = 0;      ///< acknowledged since this buffer was opened
  std::uint32_t max_episode_id = 0;      ///< largest episode id stored since it was opened
  std::uint64_t duplicates_skipped = 0;  ///< re-sent transitions not stored again, since opened
};

/// The durable replay buffer: demonstrations are kept forever, online
/// transitions are evicted oldest first beyond the capacity; every
/// acknowledged insert is on disk (checksummed, fdatasync'ed) and is restored
/// when a buffer is opened on the same directory. Thread-safe: samples may run
/// concurrently with inserts.
class ReplayBuffer : public core::TransitionStore {
 public:
  /// Opens (and recovers) the directory. A torn tail is truncated and listed
  /// in recoveryReport(), as is a cut (options.cut_from_episode).
  /// @throws StorageError for corrupt or foreign files, and for a cut that
  /// would remove transitions stored before some that it keeps.
  explicit ReplayBuffer(ReplayOptions options);

  /// Validates every transition first (nothing is stored if one is invalid),
  /// then stores all durably. A transition whose episode (demo or online)
  /// already holds its step or a later one is one stored before: a request
  /// re-sent after the buffer restarted between storing and answering it. It
  /// is not stored again (counts().duplicates_skipped). @return the number
  /// newly stored. @throws InvalidInput naming the index and field of the
  /// first bad one.
  std::size_t insert(const std::vector<core::Transition>& transitions) override;
  /// As above, keeping the transitions' image buffers instead of copying them.
  std::size_t insert(std::vector<core::Transition>&& transitions);

  /// Uniform sample with replacement; `demo_fraction` < 0 uses the configured
  /// share (0 = uniform over everything). @throws InvalidInput when empty.
  core::Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const override;

  /// Demo frames only (obs of demo transitions), for contrastive pre-training.
  /// @throws InvalidInput when there are no demos.
  core::Batch sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const override;

  ReplayCounts counts() const;
  std::uint64_t demoEpisodes() const override { return counts().demo_episodes; }
  std::uint64_t demoTransitions() const override { return counts().demo_transitions; }
  std::uint64_t size() const override;
  std::uint32_t maxEpisodeId() const override { return counts().max_episode_id; }
  const std::vector<std::string>& recoveryReport() const { return report_; }

  /// Image buffers held in memory (consecutive steps of an episode share
  /// one); O(size), for statistics and tests.
  std::uint64_t distinctFrames() const;

  /// The stored demo transitions in insertion order (for export).
  std::vector<core::Transition> demos() const;

  /// Whether `name` (a file name, no directory) is one of the files a buffer
  /// writes into its directory: a segment of its demo or online log.
  static bool isLogFile(const std::string& name);

  /// Encodes one transition as a self-contained log record payload.
  static std::string encode(const core::Transition& t);
  /// Decodes a record payload. A record that continues its episode's
  /// previous record (`*continues` set) carries no obs: it is that record's
  /// next_obs. @throws StorageError for a payload that is no transition.
  static core::Transition decode(const std::uint8_t* data, std::size_t size, bool* continues);

 private:
  using Frame = std::shared_ptr<const std::vector<std::uint8_t>>;

  // One stored transition. Within an episode, next_obs of step t and obs of
  // step t + 1 are the same frame and share one buffer, so memory stays close
  // to one image per transition.
  struct Entry {
    Frame obs;
    Frame next_obs;
    core::Action action;
    float reward = 0.0F;
    bool done = false;
    bool terminal = false;
    bool is_demo = false;
    std::uint32_t episode_id = 0;
    std::uint32_t step = 0;
    std::uint64_t segment = 0;
  };

  // Previous frame of an episode still open: the last stored next_obs of
  // (is_demo, episode_id), at `step`, stored in `segment`.
  struct OpenFrame {
    std::uint32_t step = 0;
    Frame frame;
    std::uint64_t segment = 0;
  };
  using EpisodeKey = std::pair<bool, std::uint32_t>;

  /// `shared_obs`: the frame t.obs is known to equal (no comparison).
  void add(core::Transition t, std::uint64_t segment, Frame shared_obs = nullptr);
  // Writes the demo (or online) transitions of `transitions` to `log` in one
  // durable append; returns the segment (0 when there were none). Needs
  // write_mutex_.
  std::uint64_t appendRecords(const std::vector<core::Transition>& transitions, bool demos,
                              SegmentLog* log);
  void evict();
  void appendTo(core::Batch* batch, const Entry& e) const;
  core::Transition toTransition(const Entry& e) const;

  ReplayOptions options_;
  SegmentLog demo_log_;
  SegmentLog online_log_;
  std::vector<std::string> report_;

  mutable std::shared_mutex mutex_;  // guards the in-memory state below
  std::mutex write_mutex_;           // serialises appends to the logs
  std::vector<Entry> demos_;
  std::deque<Entry> online_;
  std::map<std::uint64_t, std::size_t> online_segment_live_;  // segment -> live entries
  std::map<std::uint32_t, std::size_t> demo_episodes_;
  std::map<std::uint32_t, std::size_t> online_episodes_;
  // Per episode still open, for frame sharing in memory and on disk. Changed
  // only under both locks, so a holder of write_mutex_ may read it.
  std::map<EpisodeKey, OpenFrame> open_frames_;
  // Last step stored per episode with transitions in memory, to recognise a
  // re-sent request. Changed only under both locks.
  std::map<EpisodeKey, std::uint32_t> last_step_;
  // Episodes in memory with a stored transition that paid a reward > 0; an
  // online one is dropped when its last transition is evicted.
  std::set<EpisodeKey> rewarded_;
  std::uint64_t inserted_total_ = 0;
  std::uint64_t duplicates_skipped_ = 0;
  std::uint32_t max_episode_id_ = 0;
};

}  // namespace replay
}  // namespace coder
