#include "coder/ros/replay_conversions.h"

#include <string>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

coder::Transition toMsg(const core::Transition& t) {
  coder::Transition m;
  m.height = static_cast<std::uint16_t>(t.height);
  m.width = static_cast<std::uint16_t>(t.width);
  m.channels = static_cast<std::uint8_t>(t.channels);
  m.obs = t.obs;
  m.next_obs = t.next_obs;
  m.action = toMsg(t.action);
  m.reward = t.reward;
  m.done = t.done;
  m.terminal = t.terminal;
  m.is_demo = t.is_demo;
  m.episode_id = t.episode_id;
  m.step = t.step;
  return m;
}

core::Transition fromMsg(const coder::Transition& m) {
  core::Transition t;
  t.height = m.height;
  t.width = m.width;
  t.channels = m.channels;
  t.obs = m.obs;
  t.next_obs = m.next_obs;
  t.action = fromMsg(m.action);
  t.reward = m.reward;
  t.done = m.done;
  t.terminal = m.terminal;
  t.is_demo = m.is_demo;
  t.episode_id = m.episode_id;
  t.step = m.step;
  t.validate();
  return t;
}

coder::PackedBatch toMsg(const core::Batch& b) {
  coder::PackedBatch m;
  m.batch_size = static_cast<std::uint32_t>(b.size);
  m.height = static_cast<std::uint16_t>(b.height);
  m.width = static_cast<std::uint16_t>(b.width);
  m.channels = static_cast<std::uint8_t>(b.channels);
  m.obs = b.obs;
  m.next_obs = b.next_obs;
  m.actions = b.actions;
  m.rewards = b.rewards;
  m.terminals = b.terminals;
  m.is_demo = b.is_demo;
  m.rewarded = b.rewarded;
  return m;
}

core::Batch fromMsg(const coder::PackedBatch& m) {
  core::Batch b;
  b.size = static_cast<int>(m.batch_size);
  b.height = m.height;
  b.width = m.width;
  b.channels = m.channels;
  const std::size_t n = m.batch_size;
  const std::size_t image = b.imageBytes();
  auto check = [&](const char* field, std::size_t got, std::size_t expected) {
    if (got != expected) {
      throw InvalidInput(std::string("packed batch.") + field + ": expected " +
                         std::to_string(expected) + " values for " + std::to_string(n) +
                         " transitions, got " + std::to_string(got));
    }
  };
  check("obs", m.obs.size(), n * image);
  if (!m.next_obs.empty()) {
    check("next_obs", m.next_obs.size(), n * image);
  }
  check("actions", m.actions.size(), 4 * n);
  check("rewards", m.rewards.size(), n);
  check("terminals", m.terminals.size(), n);
  b.obs = m.obs;
  b.next_obs = m.next_obs;
  b.actions = m.actions;
  b.rewards = m.rewards;
  b.terminals = m.terminals;
  b.is_demo = m.is_demo;
  b.rewarded = m.rewarded;
  return b;
}

coder::ReplayStats toMsg(const replay::ReplayCounts& c) {
  coder::ReplayStats m;
  m.demo_transitions = c.demo_transitions;
  m.online_transitions = c.online_transitions;
  m.demo_episodes = c.demo_episodes;
  m.online_episodes = c.online_episodes;
  m.capacity = c.capacity;
  m.disk_bytes = c.disk_bytes;
  m.inserted_total = c.inserted_total;
  m.max_episode_id = c.max_episode_id;
  return m;
}

}  // namespace bridge
}  // namespace coder
