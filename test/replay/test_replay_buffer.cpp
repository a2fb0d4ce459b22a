#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <string>

#include "coder/core/error.h"
#include "coder/replay/crc32c.h"
#include "coder/replay/replay_buffer.h"

namespace coder {
namespace replay {
namespace {

constexpr int kSide = 8;

core::Transition makeTransition(std::uint32_t episode, std::uint32_t step, bool demo) {
  core::Transition t;
  t.channels = 6;
  t.height = kSide;
  t.width = kSide;
  t.obs.assign(t.imageBytes(), static_cast<std::uint8_t>(step));
  t.next_obs.assign(t.imageBytes(), static_cast<std::uint8_t>(step + 1));
  t.obs[0] = static_cast<std::uint8_t>(episode);
  t.action = {0.1F * static_cast<float>(step % 10), -0.5F, 0.25F, demo ? 1.0F : -1.0F};
  t.reward = step % 5 == 4 ? 1.0F : 0.0F;
  t.done = step % 5 == 4;
  t.terminal = t.done;
  t.is_demo = demo;
  t.episode_id = episode;
  t.step = step;
  return t;
}

// Step `step` of an episode of `length` whose frames chain (next_obs of step
// s is the obs of step s + 1), each frame distinct.
core::Transition chainedStep(std::uint32_t episode, std::uint32_t step, bool demo,
                             std::uint32_t length = 5) {
  core::Transition t = makeTransition(episode, step, demo);
  auto frame = [&](std::uint32_t s) {
    std::vector<std::uint8_t> f(t.imageBytes(), static_cast<std::uint8_t>(episode * 31 + s * 7));
    f[0] = static_cast<std::uint8_t>(episode);
    f[1] = static_cast<std::uint8_t>(s);
    f[2] = static_cast<std::uint8_t>(episode >> 8);
    return f;
  };
  t.obs = frame(step);
  t.next_obs = frame(step + 1);
  t.done = t.terminal = step + 1 == length;
  return t;
}

// A segment file written by hand: header of `version`, then the payloads.
void writeSegment(const std::string& path, std::uint32_t version,
                  const std::vector<std::string>& payloads) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write("CODERRB\0", 8);
  const std::uint32_t reserved = 0;
  out.write(reinterpret_cast<const char*>(&version), 4);
  out.write(reinterpret_cast<const char*>(&reserved), 4);
  for (const auto& p : payloads) {
    const auto length = static_cast<std::uint32_t>(p.size());
    const std::uint32_t crc = crc32c(p.data(), p.size());
    out.write(reinterpret_cast<const char*>(&length), 4);
    out.write(reinterpret_cast<const char*>(&crc), 4);
    out.write(p.data(), static_cast<std::streamsize>(p.size()));
  }
}

std::uint32_t segmentVersion(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[12] = {0};
  in.read(header, sizeof(header));
  std::uint32_t version = 0;
  std::memcpy(&version, header + 8, 4);
  return version;
}

class ReplayBufferTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/coder_replay_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  ReplayOptions options(std::size_t capacity = 1000) const {
    ReplayOptions o;
    o.directory = dir_;
    o.capacity = capacity;
    o.height = kSide;
    o.width = kSide;
    o.segment_bytes = 16 * 1024;
    return o;
  }
  std::string dir_;
};

TEST_F(ReplayBufferTest, EvictionRemovesOldestOnlineAndNeverDemos) {
  ReplayBuffer buffer(options(30));
  for (std::uint32_t s = 0; s < 20; ++s) {
    buffer.insert({makeTransition(1, s, true)});
  }
  for (std::uint32_t s = 0; s < 200; ++s) {
    buffer.insert({makeTransition(100 + s / 5, s % 5, false)});
  }
  const ReplayCounts c = buffer.counts();
  EXPECT_EQ(c.demo_transitions, 20U);
  EXPECT_EQ(c.online_transitions, 10U);
  EXPECT_EQ(c.demo_episodes, 1U);
  EXPECT_EQ(c.online_episodes, 2U);  // the two newest episodes
  EXPECT_EQ(buffer.demos().size(), 20U);
  // Evicted segments are deleted from disk, and eviction survives a reload.
  const std::uint64_t disk = c.disk_bytes;
  EXPECT_LT(disk, 200U * ReplayBuffer::encode(makeTransition(0, 0, false)).size() / 2);
  ReplayBuffer reloaded(options(30));
  EXPECT_EQ(reloaded.counts().demo_transitions, 20U);
  EXPECT_EQ(reloaded.counts().online_transitions, 10U);
}

TEST_F(ReplayBufferTest, KnowsTheFilesItWritesIntoItsDirectory) {
  {
    ReplayBuffer buffer(options());
    buffer.insert({makeTransition(1, 0, true), makeTransition(2, 0, false)});
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_TRUE(ReplayBuffer::isLogFile(entry.path().filename().string())) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 2);  // one demo and one online segment
  EXPECT_TRUE(ReplayBuffer::isLogFile("demo-000001.log"));
  EXPECT_TRUE(ReplayBuffer::isLogFile("online-123456.log"));
  for (const char* other : {"notes.txt", "demo-1.log", "demo-00000x.log", "online-000001.log.bak",
                            "offline-000001.log", "demo-000001.txt", ""}) {
    EXPECT_FALSE(ReplayBuffer::isLogFile(other)) << other;
  }
}

TEST_F(ReplayBufferTest, ARequestResentAfterARestartIsNotStoredTwice) {
  const std::vector<core::Transition> request{chainedStep(3, 0, false), chainedStep(3, 1, false)};
  {
    ReplayBuffer buffer(options());
    EXPECT_EQ(buffer.insert(request), 2U);
  }
  // The node restarted after storing the request but before answering it:
  // the client sends it again.
  ReplayBuffer buffer(options());
  EXPECT_EQ(buffer.insert(request), 0U);
  EXPECT_EQ(buffer.counts().online_transitions, 2U);
  EXPECT_EQ(buffer.counts().duplicates_skipped, 2U);
  // Only what was stored before is skipped; the episode goes on.
  EXPECT_EQ(buffer.insert({chainedStep(3, 1, false), chainedStep(3, 2, false)}), 1U);
  EXPECT_EQ(buffer.counts().online_transitions, 3U);
  EXPECT_EQ(buffer.counts().duplicates_skipped, 3U);
  // Demo steps of the same episode id (an intervention) are another stream.
  EXPECT_EQ(buffer.insert({chainedStep(3, 0, true)}), 1U);
  EXPECT_EQ(buffer.counts().demo_transitions, 1U);
  EXPECT_EQ(ReplayBuffer(options()).counts().online_transitions, 3U);
}

TEST_F(ReplayBufferTest, AnEvictedEpisodeIsForgotten) {
  ReplayOptions o = options();
  o.capacity = 2;
  ReplayBuffer buffer(o);
  buffer.insert({chainedStep(1, 0, false), chainedStep(1, 1, false)});
  buffer.insert({chainedStep(2, 0, false), chainedStep(2, 1, false)});  // evicts episode 1
  EXPECT_EQ(buffer.insert({chainedStep(1, 1, false)}), 1U);
  EXPECT_EQ(buffer.counts().duplicates_skipped, 0U);
}

TEST_F(ReplayBufferTest, CreatesMissingParentDirectories) {
  ReplayOptions o = options();
  o.directory = dir_ + "/run/a/replay";
  ReplayBuffer buffer(o);
  buffer.insert({makeTransition(1, 0, true)});
  EXPECT_EQ(ReplayBuffer(o).counts().demo_transitions, 1U);
}

TEST_F(ReplayBufferTest, DemoFractionIsRespected) {
  ReplayBuffer buffer(options());
  std::vector<core::Transition> batch;
  for (std::uint32_t s = 0; s < 50; ++s) {
    batch.push_back(makeTransition(1, s, true));
  }
  for (std::uint32_t s = 0; s < 450; ++s) {
    batch.push_back(makeTransition(2 + s / 50, s % 50, false));
  }
  buffer.insert(batch);
  std::mt19937_64 rng(42);
  auto demoShare = [&](double fraction) {
    std::size_t demos = 0;
    for (int i = 0; i < 50; ++i) {
      const core::Batch b = buffer.sample(128, fraction, &rng);
      for (auto d : b.is_demo) {
        demos += d;
      }
    }
    return static_cast<double>(demos) / (50.0 * 128.0);
  };
  EXPECT_NEAR(demoShare(0.5), 0.5, 0.01);
  EXPECT_NEAR(demoShare(0.25), 0.25, 0.01);
  // Uniform: demos are 10 % of the data; 6400 draws give a std of about 0.004.
  EXPECT_NEAR(demoShare(0.0), 0.1, 0.02);
  const core::Batch frames = buffer.sampleDemoFrames(64, &rng);
  EXPECT_EQ(frames.obs.size(), 64U * 6 * kSide * kSide);
}

TEST_F(ReplayBufferTest, ABatchFlagsTheTransitionsOfEpisodesThatEarnedAReward) {
  // Online episode 1 pays nothing; online episode 2 pays at its last step,
  // which flags its earlier steps too; demo episode 1 (another episode than
  // online 1) pays nothing either.
  std::vector<core::Transition> stored;
  for (std::uint32_t s = 0; s < 4; ++s) {
    stored.push_back(makeTransition(1, s, false));
  }
  for (std::uint32_t s = 0; s < 5; ++s) {
    stored.push_back(makeTransition(2, s, false));
  }
  for (std::uint32_t s = 0; s < 3; ++s) {
    stored.push_back(makeTransition(1, s, true));
  }
  auto check = [](const core::Batch& b) {
    ASSERT_EQ(b.rewarded.size(), static_cast<std::size_t>(b.size));
    int flagged = 0;
    for (int i = 0; i < b.size; ++i) {
      const std::uint8_t episode = b.obs[static_cast<std::size_t>(i) * b.imageBytes()];
      const bool demo = b.is_demo[static_cast<std::size_t>(i)] != 0;
      EXPECT_EQ(b.rewarded[static_cast<std::size_t>(i)], !demo && episode == 2 ? 1 : 0)
          << "episode " << int(episode) << (demo ? " (demo)" : "");
      flagged += b.rewarded[static_cast<std::size_t>(i)];
    }
    EXPECT_GT(flagged, 0);
    EXPECT_LT(flagged, b.size);
  };
  std::mt19937_64 rng(3);
  {
    ReplayBuffer buffer(options());
    buffer.insert(stored);
    check(buffer.sample(200, 0.0, &rng));
  }
  // Reopened, the buffer knows again which episodes paid.
  ReplayBuffer reloaded(options());
  check(reloaded.sample(200, 0.0, &rng));
}

TEST_F(ReplayBufferTest, ReloadRestoresExactlyWhatWasStored) {
  std::vector<core::Transition> stored;
  {
    ReplayBuffer buffer(options());
    for (std::uint32_t s = 0; s < 40; ++s) {
      stored.push_back(makeTransition(s / 10, s % 10, s < 10));
    }
    buffer.insert(stored);
  }
  ReplayBuffer reloaded(options());
  EXPECT_TRUE(reloaded.recoveryReport().empty());
  EXPECT_EQ(reloaded.counts().demo_transitions, 10U);
  EXPECT_EQ(reloaded.counts().online_transitions, 30U);
  EXPECT_EQ(reloaded.maxEpisodeId(), 3U);  // new episodes of a restarted actor start above it
  const auto demos = reloaded.demos();
  for (std::size_t i = 0; i < demos.size(); ++i) {
    EXPECT_EQ(ReplayBuffer::encode(demos[i]), ReplayBuffer::encode(stored[i])) << i;
  }
}

TEST_F(ReplayBufferTest, ConsecutiveStepsShareOneFrameAndReadBackExactly) {
  // An episode whose next_obs of step t is the obs of step t + 1.
  std::vector<core::Transition> episode;
  for (std::uint32_t s = 0; s < 10; ++s) {
    core::Transition t = makeTransition(5, s, true);
    t.obs.assign(t.imageBytes(), static_cast<std::uint8_t>(s));
    t.next_obs.assign(t.imageBytes(), static_cast<std::uint8_t>(s + 1));
    t.done = t.terminal = s == 9;
    episode.push_back(t);
  }
  {
    ReplayBuffer buffer(options());
    buffer.insert(episode);
    EXPECT_EQ(buffer.distinctFrames(), 11U);  // not 20
  }
  ReplayBuffer reloaded(options());
  EXPECT_EQ(reloaded.distinctFrames(), 11U);
  const auto back = reloaded.demos();
  ASSERT_EQ(back.size(), episode.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(ReplayBuffer::encode(back[i]), ReplayBuffer::encode(episode[i])) << i;
  }
}

TEST_F(ReplayBufferTest, ContinuingStepsStoreOneFrameOnDiskAndReloadExactly) {
  std::vector<core::Transition> episode;
  for (std::uint32_t s = 0; s < 30; ++s) {
    episode.push_back(chainedStep(1, s, true, 30));
  }
  std::uint64_t disk = 0;
  {
    ReplayBuffer buffer(options());
    for (std::uint32_t s = 0; s < 15; ++s) {
      buffer.insert({episode[s]});  // continuing the previous append
    }
    buffer.insert(std::vector<core::Transition>(episode.begin() + 15, episode.end()));
    disk = buffer.counts().disk_bytes;
  }
  const std::size_t full = SegmentLog::kRecordHeaderSize + ReplayBuffer::encode(episode[0]).size();
  const std::size_t image = episode[0].imageBytes();
  // One full record, 29 without their obs, two segment headers (demo, online).
  EXPECT_EQ(disk, 2 * SegmentLog::kHeaderSize + full + 29 * (full - image));
  ReplayBuffer reloaded(options());
  EXPECT_TRUE(reloaded.recoveryReport().empty());
  EXPECT_EQ(reloaded.distinctFrames(), 31U);
  const auto back = reloaded.demos();
  ASSERT_EQ(back.size(), episode.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(ReplayBuffer::encode(back[i]), ReplayBuffer::encode(episode[i])) << i;
  }
}

TEST_F(ReplayBufferTest, EpisodesSpanningSegmentsAndEvictionReloadExactly) {
  // 16 kB segments hold about 38 continuing records: every episode spans
  // segments, and eviction deletes segments that episodes continue from.
  std::vector<core::Transition> demos;
  {
    ReplayBuffer buffer(options(130));
    for (std::uint32_t s = 0; s < 60; ++s) {
      demos.push_back(chainedStep(1, s, true, 60));
      buffer.insert({demos.back()});
    }
    for (std::uint32_t i = 0; i < 200; ++i) {
      buffer.insert({chainedStep(10 + i / 50, i % 50, false, 50)});
    }
    EXPECT_EQ(buffer.counts().online_transitions, 70U);
  }
  ReplayBuffer reloaded(options(130));
  EXPECT_TRUE(reloaded.recoveryReport().empty());
  EXPECT_EQ(reloaded.counts().online_transitions, 70U);
  const auto back = reloaded.demos();
  ASSERT_EQ(back.size(), demos.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(ReplayBuffer::encode(back[i]), ReplayBuffer::encode(demos[i])) << i;
  }
  std::mt19937_64 rng(5);
  const core::Batch b = reloaded.sample(256, 0.0, &rng);
  const std::size_t bytes = b.imageBytes();
  for (int i = 0; i < b.size; ++i) {  // every next_obs is the frame after its obs
    EXPECT_EQ(b.next_obs[i * bytes + 1], static_cast<std::uint8_t>(b.obs[i * bytes + 1] + 1));
    EXPECT_EQ(b.next_obs[i * bytes], b.obs[i * bytes]);
  }
}

TEST_F(ReplayBufferTest, VersionOneSegmentsAreReadAndNewRecordsGoToANewSegment) {
  const std::string old_segment = dir_ + "/online-000001.log";
  writeSegment(old_segment, 1,
               {ReplayBuffer::encode(chainedStep(3, 0, false)),
                ReplayBuffer::encode(chainedStep(3, 1, false))});
  {
    ReplayBuffer buffer(options());
    EXPECT_EQ(buffer.counts().online_transitions, 2U);
    buffer.insert({chainedStep(3, 2, false)});
  }
  EXPECT_EQ(segmentVersion(old_segment), 1U);
  EXPECT_EQ(segmentVersion(dir_ + "/online-000002.log"), SegmentLog::kVersion);
  ReplayBuffer reloaded(options());
  EXPECT_EQ(reloaded.counts().online_transitions, 3U);
  EXPECT_EQ(reloaded.counts().online_episodes, 1U);
}

TEST_F(ReplayBufferTest, ContinuationWithoutItsPreviousStepIsCorruption) {
  const core::Transition t = chainedStep(4, 3, true);
  std::string record = ReplayBuffer::encode(t);
  record[0] = 2;  // a continuing record: no obs
  record.erase(36, t.imageBytes());
  const std::string path = dir_ + "/demo-000001.log";
  writeSegment(path, 2, {record, ReplayBuffer::encode(chainedStep(4, 4, true))});
  try {
    ReplayBuffer buffer(options());
    FAIL() << "a continuation of nothing was accepted";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find("episode 4 step 3 continues a step that is not before it"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(dir_ + "/demo-"), std::string::npos) << e.what();
  }
}

TEST_F(ReplayBufferTest, EveryAcknowledgedInsertSurvivesSigkill) {
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fds[0]);
    ReplayBuffer buffer(options(100000));
    for (std::uint32_t i = 0;; ++i) {
      buffer.insert({chainedStep(i / 5, i % 5, i % 7 == 0)});
      // Acknowledge only after insert() returned.
      if (write(pipe_fds[1], &i, sizeof(i)) != sizeof(i)) {
        _exit(1);
      }
    }
  }
  close(pipe_fds[1]);
  std::mt19937 rng(static_cast<unsigned>(getpid()));
  const int target = 100 + static_cast<int>(rng() % 200);
  std::uint32_t last_ack = 0;
  int acks = 0;
  while (acks < target && read(pipe_fds[0], &last_ack, sizeof(last_ack)) == sizeof(last_ack)) {
    ++acks;
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  // Acknowledgements still in the pipe were sent before the kill: count them too.
  std::uint32_t v = 0;
  while (read(pipe_fds[0], &v, sizeof(v)) == sizeof(v)) {
    last_ack = v;
  }
  close(pipe_fds[0]);
  ASSERT_GT(acks, 0);

  ReplayBuffer recovered(options(100000));
  const ReplayCounts c = recovered.counts();
  const std::uint64_t total = c.demo_transitions + c.online_transitions;
  EXPECT_GE(total, last_ack + 1U) << "an acknowledged transition was lost";
  EXPECT_LE(total, last_ack + 2U) << "at most the one unacknowledged insert may appear";
  // What was recovered is exactly a prefix of what was sent, intact.
  std::uint64_t expected_demos = 0;
  for (std::uint64_t i = 0; i < total; ++i) {
    expected_demos += i % 7 == 0 ? 1 : 0;
  }
  EXPECT_EQ(c.demo_transitions, expected_demos);
  const auto demos = recovered.demos();
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::uint32_t i = static_cast<std::uint32_t>(7 * d);
    EXPECT_EQ(ReplayBuffer::encode(demos[d]),
              ReplayBuffer::encode(chainedStep(i / 5, i % 5, true)));
  }
  std::mt19937_64 srng(1);
  const core::Batch b = recovered.sample(256, 0.0, &srng);
  const std::size_t bytes = b.imageBytes();
  for (int i = 0; i < b.size; ++i) {
    EXPECT_EQ(b.next_obs[i * bytes + 1], static_cast<std::uint8_t>(b.obs[i * bytes + 1] + 1));
    EXPECT_FLOAT_EQ(b.actions[4 * i + 1], -0.5F);
  }
}

TEST_F(ReplayBufferTest, TornTailIsTruncatedAndReported) {
  {
    ReplayBuffer buffer(options());
    buffer.insert({makeTransition(1, 0, false), makeTransition(1, 1, false)});
  }
  const std::string path = dir_ + "/online-000001.log";
  const std::string record = ReplayBuffer::encode(makeTransition(1, 2, false));
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    const std::uint32_t length = static_cast<std::uint32_t>(record.size());
    out.write(reinterpret_cast<const char*>(&length), 4);
    out.write("\0\0\0\0", 4);
    out.write(record.data(), 100);  // the crash hit mid-record
  }
  std::ifstream size_probe(path, std::ios::binary | std::ios::ate);
  const auto torn_size = static_cast<std::size_t>(size_probe.tellg());
  ReplayBuffer buffer(options());
  ASSERT_EQ(buffer.recoveryReport().size(), 1U);
  const std::string& report = buffer.recoveryReport()[0];
  EXPECT_NE(report.find(path + ": torn record at offset " + std::to_string(torn_size - 108)),
            std::string::npos)
      << report;
  EXPECT_EQ(buffer.counts().online_transitions, 2U);
  // New inserts go on cleanly after the truncation.
  buffer.insert({makeTransition(1, 2, false)});
  ReplayBuffer again(options());
  EXPECT_TRUE(again.recoveryReport().empty());
  EXPECT_EQ(again.counts().online_transitions, 3U);
}

// Every plain file in `dir` by name, with its bytes.
std::map<std::string, std::string> directoryFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) {
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    files[entry.path().filename().string()] =
        std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  return files;
}

// A run's replay: one demo episode (1), then online episodes 2, 3 and the
// first 20 steps of 4 (where a crash stopped it), one insert per step as the
// training loop makes them. `upto` stops after that episode instead.
void storeRun(ReplayBuffer* buffer, std::uint32_t upto = 4) {
  for (std::uint32_t s = 0; s < 5; ++s) {
    buffer->insert({chainedStep(1, s, true, 5)});
  }
  for (std::uint32_t episode = 2; episode <= upto; ++episode) {
    for (std::uint32_t s = 0; s < (episode == 4 ? 20U : 50U); ++s) {
      buffer->insert({chainedStep(episode, s, false, 50)});
    }
  }
}

TEST_F(ReplayBufferTest, ACutLeavesTheLogAsItStoodBeforeTheCutEpisodes) {
  // The same inserts up to episode 2 in another directory: what the log held
  // at a checkpoint after episode 2. 16 kB segments: the cut starts inside a
  // segment and deletes the later ones.
  const std::string checkpoint_dir = dir_ + "/at_checkpoint";
  ReplayOptions at_checkpoint = options();
  at_checkpoint.directory = checkpoint_dir;
  {
    ReplayBuffer run(options());
    storeRun(&run);
    ReplayBuffer reference(at_checkpoint);
    storeRun(&reference, 2);
  }
  const auto crashed = directoryFiles(dir_);
  const auto expected = directoryFiles(checkpoint_dir);
  ASSERT_GT(crashed.size(), expected.size());
  ReplayOptions cut = options();
  cut.cut_from_episode = 3;
  {
    ReplayBuffer buffer(cut);
    EXPECT_EQ(buffer.counts().demo_transitions, 5U);
    EXPECT_EQ(buffer.counts().online_transitions, 50U);
    EXPECT_EQ(buffer.counts().online_episodes, 1U);
    EXPECT_EQ(buffer.maxEpisodeId(), 2U);
    const auto& report = buffer.recoveryReport();
    ASSERT_FALSE(report.empty());
    EXPECT_EQ(report.back(),
              "removed 0 demo and 70 online transition(s) of the episodes from 3 on");
    EXPECT_NE(report.front().find(": cut at offset "), std::string::npos) << report.front();
    EXPECT_NE(report.front().find("later segment(s) deleted"), std::string::npos) << report.front();
    // On disk the log is now byte for byte the one at the checkpoint.
    EXPECT_EQ(directoryFiles(dir_), expected);
    // Episode 3 played again goes where the first try went, as at the checkpoint.
    for (std::uint32_t s = 0; s < 50; ++s) {
      buffer.insert({chainedStep(3, s, false, 50)});
    }
  }
  {
    ReplayBuffer reference(at_checkpoint);
    for (std::uint32_t s = 0; s < 50; ++s) {
      reference.insert({chainedStep(3, s, false, 50)});
    }
  }
  EXPECT_EQ(directoryFiles(dir_), directoryFiles(checkpoint_dir));
  // Resumed from the next checkpoint (after episode 3), nothing goes.
  cut.cut_from_episode = 4;
  ReplayBuffer again(cut);
  EXPECT_EQ(again.counts().online_transitions, 100U);
  EXPECT_EQ(again.maxEpisodeId(), 3U);
  EXPECT_TRUE(again.recoveryReport().empty());
}

TEST_F(ReplayBufferTest, ACutFromTheFirstEpisodeEmptiesBothLogs) {
  {
    ReplayBuffer run(options());
    storeRun(&run);
  }
  ReplayOptions cut = options();
  cut.cut_from_episode = 1;
  {
    ReplayBuffer buffer(cut);
    EXPECT_EQ(buffer.size(), 0U);
    EXPECT_EQ(buffer.maxEpisodeId(), 0U);
    EXPECT_EQ(buffer.recoveryReport().back(),
              "removed 5 demo and 120 online transition(s) of the episodes from 1 on");
    buffer.insert({chainedStep(1, 0, true, 5)});
  }
  ReplayBuffer reloaded(options());
  EXPECT_EQ(reloaded.counts().demo_transitions, 1U);
  EXPECT_EQ(reloaded.counts().online_transitions, 0U);
}

TEST_F(ReplayBufferTest, ACutThatWouldLoseAnEarlierEpisodeIsRefusedAndRemovesNothing) {
  {
    // Two actors: episode 3 went on after episode 5 began. The demo log's
    // episode 6 would be cut; the refusal must leave it too.
    ReplayBuffer buffer(options());
    buffer.insert({chainedStep(6, 0, true), chainedStep(6, 1, true)});
    buffer.insert({chainedStep(3, 0, false), chainedStep(5, 0, false)});
    buffer.insert({chainedStep(3, 1, false), chainedStep(5, 1, false)});
  }
  const auto before = directoryFiles(dir_);
  ReplayOptions cut = options();
  cut.cut_from_episode = 4;
  try {
    ReplayBuffer buffer(cut);
    FAIL() << "a cut that would lose episode 3 was made";
  } catch (const StorageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("episode 3 was stored after episode 5, so cutting the episodes from 4 "
                           "on would lose it; nothing was removed"),
              std::string::npos)
        << message;
  }
  EXPECT_EQ(directoryFiles(dir_), before);
  ReplayBuffer buffer(options());
  EXPECT_EQ(buffer.counts().demo_transitions, 2U);
  EXPECT_EQ(buffer.counts().online_transitions, 4U);
}

TEST_F(ReplayBufferTest, CorruptionInTheMiddleIsAnErrorNamingFileAndOffset) {
  {
    ReplayBuffer buffer(options());
    buffer.insert(
        {makeTransition(1, 0, true), makeTransition(1, 1, true), makeTransition(1, 2, true)});
  }
  const std::string path = dir_ + "/demo-000001.log";
  const std::size_t record =
      SegmentLog::kRecordHeaderSize + ReplayBuffer::encode(makeTransition(1, 0, true)).size();
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(SegmentLog::kHeaderSize + record + 50));
    f.put('\x7f');
  }
  try {
    ReplayBuffer buffer(options());
    FAIL() << "corruption was not detected";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": checksum mismatch in the record at offset " +
                                         std::to_string(SegmentLog::kHeaderSize + record)),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ReplayBufferTest, OtherFormatVersionIsRejected) {
  { ReplayBuffer buffer(options()); }
  const std::string path = dir_ + "/online-000001.log";
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(8);
    const std::uint32_t version = 7;
    f.write(reinterpret_cast<const char*>(&version), 4);
  }
  try {
    ReplayBuffer buffer(options());
    FAIL();
  } catch (const StorageError& e) {
    EXPECT_NE(
        std::string(e.what()).find("replay format version 7, this build reads versions 1 to 2"),
        std::string::npos)
        << e.what();
  }
}

TEST_F(ReplayBufferTest, BadTransitionsAreRejectedWholeNamingTheField) {
  ReplayBuffer buffer(options());
  auto expectRejected = [&](core::Transition bad, const std::string& field) {
    try {
      buffer.insert({makeTransition(1, 0, false), bad});
      FAIL() << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("transitions[1]: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  core::Transition t = makeTransition(1, 1, false);
  t.obs.resize(10);
  expectRejected(t, "transition.obs: expected 384 bytes");
  t = makeTransition(1, 1, false);
  t.height = 9;
  expectRejected(t, "transition.height: expected 8, got 9");
  t = makeTransition(1, 1, false);
  t.action.dy = std::numeric_limits<float>::quiet_NaN();
  expectRejected(t, "action.dy: value is NaN");
  t = makeTransition(1, 1, false);
  t.action.gripper = 1.5F;
  expectRejected(t, "action.gripper: value 1.5 is outside [-1, 1]");
  t = makeTransition(1, 1, false);
  t.reward = std::numeric_limits<float>::infinity();
  expectRejected(t, "transition.reward");
  EXPECT_EQ(buffer.counts().online_transitions, 0U) << "nothing partial is stored";
  std::mt19937_64 rng(1);
  EXPECT_THROW(buffer.sample(4, 0.0, &rng), InvalidInput);
  EXPECT_THROW(buffer.sampleDemoFrames(4, &rng), InvalidInput);
}

}  // namespace
}  // namespace replay
}  // namespace coder
