#include "coder/replay/replay_buffer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_set>

#include "coder/core/error.h"

namespace coder {
namespace replay {

namespace {

// A record holds obs and next_obs, or, continuing the previous record of its
// episode in the same segment, only next_obs (its obs is that record's
// next_obs): consecutive steps share a frame on disk as in memory.
constexpr std::uint8_t kTransitionRecord = 1;
constexpr std::uint8_t kContinuingRecord = 2;  // from format version 2
constexpr std::size_t kFixedBytes = 36;
constexpr std::uint8_t kDone = 1, kTerminal = 2, kDemo = 4;
// File name prefixes of the two logs in a buffer's directory.
constexpr const char* kDemoLogPrefix = "demo";
constexpr const char* kOnlineLogPrefix = "online";

template <typename T>
void put(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <typename T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// The fixed fields of a record (everything but the images).
std::string recordHead(const core::Transition& t, std::uint8_t type) {
  std::string out;
  out.reserve(kFixedBytes);
  put<std::uint8_t>(&out, type);
  put<std::uint8_t>(&out,
                    static_cast<std::uint8_t>((t.done ? kDone : 0) | (t.terminal ? kTerminal : 0) |
                                              (t.is_demo ? kDemo : 0)));
  put<std::uint16_t>(&out, static_cast<std::uint16_t>(t.channels));
  put<std::uint16_t>(&out, static_cast<std::uint16_t>(t.height));
  put<std::uint16_t>(&out, static_cast<std::uint16_t>(t.width));
  put<std::uint32_t>(&out, t.episode_id);
  put<std::uint32_t>(&out, t.step);
  put<float>(&out, t.reward);
  for (float a : t.action.toArray()) {
    put<float>(&out, a);
  }
  return out;
}

}  // namespace

std::string ReplayBuffer::encode(const core::Transition& t) {
  std::string out = recordHead(t, kTransitionRecord);
  out.append(reinterpret_cast<const char*>(t.obs.data()), t.obs.size());
  out.append(reinterpret_cast<const char*>(t.next_obs.data()), t.next_obs.size());
  return out;
}

core::Transition ReplayBuffer::decode(const std::uint8_t* data, std::size_t size, bool* continues) {
  if (size < kFixedBytes || (data[0] != kTransitionRecord && data[0] != kContinuingRecord)) {
    throw StorageError("replay record: not a transition record (" + std::to_string(size) +
                       " bytes)");
  }
  *continues = data[0] == kContinuingRecord;
  core::Transition t;
  const std::uint8_t flags = data[1];
  t.done = (flags & kDone) != 0;
  t.terminal = (flags & kTerminal) != 0;
  t.is_demo = (flags & kDemo) != 0;
  t.channels = get<std::uint16_t>(data + 2);
  t.height = get<std::uint16_t>(data + 4);
  t.width = get<std::uint16_t>(data + 6);
  t.episode_id = get<std::uint32_t>(data + 8);
  t.step = get<std::uint32_t>(data + 12);
  t.reward = get<float>(data + 16);
  t.action = {get<float>(data + 20), get<float>(data + 24), get<float>(data + 28),
              get<float>(data + 32)};
  const std::size_t bytes = t.imageBytes();
  const std::size_t expected = kFixedBytes + (*continues ? 1 : 2) * bytes;
  if (size != expected) {
    throw StorageError("replay record: " + std::to_string(size) + " bytes, expected " +
                       std::to_string(expected) + " for its image size");
  }
  const std::uint8_t* images = data + kFixedBytes;
  if (!*continues) {
    t.obs.assign(images, images + bytes);
    images += bytes;
  }
  t.next_obs.assign(images, images + bytes);
  return t;
}

bool ReplayBuffer::isLogFile(const std::string& name) {
  return SegmentLog::isSegmentName(name, kDemoLogPrefix) ||
         SegmentLog::isSegmentName(name, kOnlineLogPrefix);
}

ReplayBuffer::ReplayBuffer(ReplayOptions options)
    : options_(std::move(options)),
      demo_log_(options_.directory, kDemoLogPrefix, options_.segment_bytes),
      online_log_(options_.directory, kOnlineLogPrefix, options_.segment_bytes) {
  if (options_.capacity < 1) {
    throw InvalidInput("replay capacity: must be at least 1 transition");
  }
  if (!(options_.demo_fraction >= 0.0 && options_.demo_fraction <= 1.0)) {
    throw InvalidInput("replay demo_fraction: " + std::to_string(options_.demo_fraction) +
                       " is outside [0, 1]");
  }
  // Per log, the first episode the cut removes a transition of (0: none
  // yet): any transition after it must go too.
  std::uint32_t first_cut[2] = {0, 0};
  auto visitor = [this](const std::string& log, std::uint32_t* cut) {
    return [this, log, cut](std::uint64_t segment, const std::uint8_t* payload, std::size_t size) {
      bool continues = false;
      if (options_.cut_from_episode > 0 && size >= kFixedBytes) {
        const auto episode = get<std::uint32_t>(payload + 8);
        if (episode >= options_.cut_from_episode) {
          if (*cut == 0) {
            *cut = episode;
          }
          return false;
        }
        if (*cut != 0) {
          throw StorageError(log + " segment " + std::to_string(segment) + ": episode " +
                             std::to_string(episode) + " was stored after episode " +
                             std::to_string(*cut) + ", so cutting the episodes from " +
                             std::to_string(options_.cut_from_episode) +
                             " on would lose it; nothing was removed");
        }
      }
      core::Transition t = decode(payload, size, &continues);
      if (!continues) {
        add(std::move(t), segment);
        return true;
      }
      const auto open = open_frames_.find({t.is_demo, t.episode_id});
      if (t.step == 0 || open == open_frames_.end() || open->second.step + 1 != t.step ||
          open->second.segment != segment) {
        throw StorageError(log + " segment " + std::to_string(segment) +
                           ": the record of episode " + std::to_string(t.episode_id) + " step " +
                           std::to_string(t.step) +
                           " continues a step that is not before it in the segment; the log is "
                           "corrupt");
      }
      add(std::move(t), segment, open->second.frame);
      return true;
    };
  };
  demo_log_.open(visitor(demo_log_.segmentPath(0), &first_cut[0]), &report_);
  online_log_.open(visitor(online_log_.segmentPath(0), &first_cut[1]), &report_);
  // Both logs were read without an error: only now does the cut touch a file.
  // One record holds one transition.
  const std::size_t demo_cut = demo_log_.commitCut(&report_);
  const std::size_t online_cut = online_log_.commitCut(&report_);
  if (demo_cut + online_cut > 0) {
    report_.push_back("removed " + std::to_string(demo_cut) + " demo and " +
                      std::to_string(online_cut) + " online transition(s) of the episodes from " +
                      std::to_string(options_.cut_from_episode) + " on");
  }
  evict();
}

void ReplayBuffer::add(core::Transition t, std::uint64_t segment, Frame shared_obs) {
  Entry e;
  const EpisodeKey key{t.is_demo, t.episode_id};
  const auto open = open_frames_.find(key);
  if (shared_obs) {
    e.obs = std::move(shared_obs);
  } else if (t.step > 0 && open != open_frames_.end() && open->second.step + 1 == t.step &&
             *open->second.frame == t.obs) {
    e.obs = open->second.frame;
  } else {
    e.obs = std::make_shared<const std::vector<std::uint8_t>>(std::move(t.obs));
  }
  e.next_obs = std::make_shared<const std::vector<std::uint8_t>>(std::move(t.next_obs));
  if (t.done) {
    open_frames_.erase(key);
  } else {
    open_frames_[key] = {t.step, e.next_obs, segment};
  }
  e.action = t.action;
  e.reward = t.reward;
  e.done = t.done;
  e.terminal = t.terminal;
  e.is_demo = t.is_demo;
  e.episode_id = t.episode_id;
  e.step = t.step;
  e.segment = segment;
  max_episode_id_ = std::max(max_episode_id_, t.episode_id);
  std::uint32_t& last = last_step_[key];
  last = std::max(last, t.step);
  if (t.reward > 0.0F) {
    rewarded_.insert(key);
  }
  if (t.is_demo) {
    ++demo_episodes_[t.episode_id];
    demos_.push_back(std::move(e));
  } else {
    ++online_segment_live_[segment];
    ++online_episodes_[t.episode_id];
    online_.push_back(std::move(e));
  }
}

core::Transition ReplayBuffer::toTransition(const Entry& e) const {
  core::Transition t;
  t.channels = options_.channels;
  t.height = options_.height;
  t.width = options_.width;
  t.obs = *e.obs;
  t.next_obs = *e.next_obs;
  t.action = e.action;
  t.reward = e.reward;
  t.done = e.done;
  t.terminal = e.terminal;
  t.is_demo = e.is_demo;
  t.episode_id = e.episode_id;
  t.step = e.step;
  return t;
}

void ReplayBuffer::evict() {
  while (!online_.empty() && demos_.size() + online_.size() > options_.capacity) {
    const Entry& oldest = online_.front();
    auto episode = online_episodes_.find(oldest.episode_id);
    if (--episode->second == 0) {
      last_step_.erase({false, oldest.episode_id});
      rewarded_.erase({false, oldest.episode_id});
      online_episodes_.erase(episode);
    }
    --online_segment_live_[oldest.segment];
    online_.pop_front();
  }
  // Segments whose transitions are all evicted go, except the one being written.
  for (auto it = online_segment_live_.begin(); it != online_segment_live_.end();) {
    if (it->second == 0 && it->first != online_log_.currentSegment()) {
      online_log_.removeSegment(it->first);
      it = online_segment_live_.erase(it);
    } else {
      ++it;
    }
  }
}

std::uint64_t ReplayBuffer::appendRecords(const std::vector<core::Transition>& transitions,
                                          bool demos, SegmentLog* log) {
  std::vector<std::string> heads;
  std::vector<SegmentLog::Record> records;
  // `across`: records may continue records of earlier appends. That is
  // allowed only when this append stays in their segment (a segment is read,
  // and deleted, whole). @return the bytes of the append.
  auto build = [&](bool across) {
    heads.clear();
    records.clear();
    heads.reserve(transitions.size());  // records point into heads
    std::size_t bytes = 0;
    std::map<EpisodeKey, const core::Transition*> previous_here;  // within this append
    for (const auto& t : transitions) {
      if (t.is_demo != demos) {
        continue;
      }
      const EpisodeKey key{t.is_demo, t.episode_id};
      bool continues = false;
      if (t.step > 0) {
        const auto here = previous_here.find(key);
        if (here != previous_here.end()) {
          const core::Transition* p = here->second;
          continues = !p->done && p->step + 1 == t.step && p->next_obs == t.obs;
        } else if (across) {
          const auto open = open_frames_.find(key);
          continues = open != open_frames_.end() && open->second.step + 1 == t.step &&
                      open->second.segment == log->currentSegment() && *open->second.frame == t.obs;
        }
      }
      previous_here[key] = &t;
      heads.push_back(recordHead(t, continues ? kContinuingRecord : kTransitionRecord));
      SegmentLog::Record r{{heads.back().data(), heads.back().size()}};
      if (!continues) {
        r.push_back({t.obs.data(), t.obs.size()});
      }
      r.push_back({t.next_obs.data(), t.next_obs.size()});
      bytes += SegmentLog::kRecordHeaderSize + kFixedBytes + (continues ? 1 : 2) * t.obs.size();
      records.push_back(std::move(r));
    }
    return bytes;
  };
  if (!log->fitsInCurrentSegment(build(true))) {
    build(false);  // the append starts a new segment
  }
  return records.empty() ? 0 : log->append(records);
}

std::size_t ReplayBuffer::insert(const std::vector<core::Transition>& transitions) {
  return insert(std::vector<core::Transition>(transitions));
}

std::size_t ReplayBuffer::insert(std::vector<core::Transition>&& transitions) {
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    try {
      transitions[i].validate(options_.channels, options_.height, options_.width);
    } catch (const InvalidInput& e) {
      throw InvalidInput("transitions[" + std::to_string(i) + "]: " + e.what() +
                         "; nothing was stored");
    }
  }
  std::lock_guard<std::mutex> write_lock(write_mutex_);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    const auto last = last_step_.find({transitions[i].is_demo, transitions[i].episode_id});
    if (last != last_step_.end() && transitions[i].step <= last->second) {
      ++skipped;
    } else if (skipped > 0) {
      transitions[i - skipped] = std::move(transitions[i]);
    }
  }
  transitions.resize(transitions.size() - skipped);
  const std::uint64_t demo_segment = appendRecords(transitions, true, &demo_log_);
  const std::uint64_t online_segment = appendRecords(transitions, false, &online_log_);
  std::unique_lock<std::shared_mutex> lock(mutex_);
  for (auto& t : transitions) {
    const std::uint64_t segment = t.is_demo ? demo_segment : online_segment;
    add(std::move(t), segment);
  }
  inserted_total_ += transitions.size();
  duplicates_skipped_ += skipped;
  evict();
  return transitions.size();
}

void ReplayBuffer::appendTo(core::Batch* batch, const Entry& e) const {
  batch->obs.insert(batch->obs.end(), e.obs->begin(), e.obs->end());
  batch->next_obs.insert(batch->next_obs.end(), e.next_obs->begin(), e.next_obs->end());
  const auto a = e.action.toArray();
  batch->actions.insert(batch->actions.end(), a.begin(), a.end());
  batch->rewards.push_back(e.reward);
  batch->terminals.push_back(e.terminal ? 1 : 0);
  batch->is_demo.push_back(e.is_demo ? 1 : 0);
  batch->rewarded.push_back(rewarded_.count({e.is_demo, e.episode_id}) > 0 ? 1 : 0);
}

core::Batch ReplayBuffer::sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  const std::size_t total = demos_.size() + online_.size();
  if (total == 0) {
    throw InvalidInput("replay sample: the buffer is empty");
  }
  if (n < 1) {
    throw InvalidInput("replay sample: batch size must be at least 1");
  }
  const double fraction = demo_fraction < 0.0 ? options_.demo_fraction : demo_fraction;
  if (fraction > 1.0) {
    throw InvalidInput("replay sample: demo_fraction " + std::to_string(fraction) +
                       " is outside [0, 1]");
  }
  core::Batch batch;
  batch.size = static_cast<int>(n);
  batch.channels = options_.channels;
  batch.height = options_.height;
  batch.width = options_.width;
  const std::size_t bytes = static_cast<std::size_t>(n) * batch.imageBytes();
  batch.obs.reserve(bytes);
  batch.next_obs.reserve(bytes);
  std::size_t from_demos = 0;
  if (fraction > 0.0 && !demos_.empty() && !online_.empty()) {
    from_demos = static_cast<std::size_t>(std::lround(fraction * static_cast<double>(n)));
  }
  std::uniform_int_distribution<std::size_t> any(0, total - 1);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t index;
    if (fraction > 0.0 && !demos_.empty() && !online_.empty()) {
      index = i < from_demos
                  ? std::uniform_int_distribution<std::size_t>(0, demos_.size() - 1)(*rng)
                  : demos_.size() +
                        std::uniform_int_distribution<std::size_t>(0, online_.size() - 1)(*rng);
    } else {
      index = any(*rng);
    }
    appendTo(&batch, index < demos_.size() ? demos_[index] : online_[index - demos_.size()]);
  }
  return batch;
}

core::Batch ReplayBuffer::sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  if (demos_.empty()) {
    throw InvalidInput("replay demo frames: there are no demonstrations in the buffer");
  }
  core::Batch batch;
  batch.size = static_cast<int>(n);
  batch.channels = options_.channels;
  batch.height = options_.height;
  batch.width = options_.width;
  std::uniform_int_distribution<std::size_t> pick(0, demos_.size() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Entry& e = demos_[pick(*rng)];
    batch.obs.insert(batch.obs.end(), e.obs->begin(), e.obs->end());
  }
  return batch;
}

ReplayCounts ReplayBuffer::counts() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  ReplayCounts c;
  c.demo_transitions = demos_.size();
  c.online_transitions = online_.size();
  c.demo_episodes = demo_episodes_.size();
  c.online_episodes = online_episodes_.size();
  c.capacity = options_.capacity;
  c.disk_bytes = demo_log_.diskBytes() + online_log_.diskBytes();
  c.inserted_total = inserted_total_;
  c.max_episode_id = max_episode_id_;
  c.duplicates_skipped = duplicates_skipped_;
  return c;
}

std::uint64_t ReplayBuffer::distinctFrames() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  std::unordered_set<const void*> frames;
  for (const auto& e : demos_) {
    frames.insert(e.obs.get());
    frames.insert(e.next_obs.get());
  }
  for (const auto& e : online_) {
    frames.insert(e.obs.get());
    frames.insert(e.next_obs.get());
  }
  return frames.size();
}

std::uint64_t ReplayBuffer::size() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return demos_.size() + online_.size();
}

std::vector<core::Transition> ReplayBuffer::demos() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  std::vector<core::Transition> out;
  out.reserve(demos_.size());
  for (const auto& e : demos_) {
    out.push_back(toTransition(e));
  }
  return out;
}

}  // namespace replay
}  // namespace coder
