// coder_bench_replay: durable inserts per second (single transitions and
// batches of 50), sample latency of a batch of 128 from a full buffer, and
// memory per transition. Usage: coder_bench_replay [--capacity 100000] [--dir D]
// The directory (default /tmp/coder_bench_replay) is emptied of replay logs
// first and removed at the end; one holding anything else is refused; a full default buffer needs
// about 6 GB of memory and 12 GB of disk.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "coder/core/command_line.h"
#include "coder/core/memory_tuning.h"
#include "coder/replay/replay_buffer.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Resident set size [bytes] from /proc.
double residentBytes() {
  std::ifstream in("/proc/self/statm");
  long pages = 0;
  long resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * 4096.0;
}

// Episodes of 50 steps whose frames chain (next_obs(t) == obs(t+1)).
class Source {
 public:
  explicit Source(int side) : side_(side), rng_(1) { frame_ = makeFrame(); }
  coder::core::Transition next() {
    coder::core::Transition t;
    t.height = t.width = side_;
    t.obs = frame_;
    frame_ = makeFrame();
    t.next_obs = frame_;
    t.action = {0.1F, -0.2F, 0.3F, 1.0F};
    t.episode_id = episode_;
    t.step = step_;
    t.done = ++step_ == 50;
    if (t.done) {
      step_ = 0;
      ++episode_;
      frame_ = makeFrame();
    }
    return t;
  }

 private:
  std::vector<std::uint8_t> makeFrame() {
    std::vector<std::uint8_t> f(static_cast<std::size_t>(6) * side_ * side_);
    const auto base = static_cast<std::uint8_t>(rng_());
    for (std::size_t i = 0; i < f.size(); i += 64) {
      f[i] = static_cast<std::uint8_t>(base + i);
    }
    return f;
  }
  int side_;
  std::mt19937 rng_;
  std::vector<std::uint8_t> frame_;
  std::uint32_t episode_ = 1;
  std::uint32_t step_ = 0;
};

// Removes the replay logs (demo-NNNNNN.log, online-NNNNNN.log) a buffer wrote into
// `dir`, and `dir` itself when that leaves it empty. Anything else there
// means the directory is not the benchmark's: it is left alone and named.
bool clearReplayDirectory(const std::string& dir, std::string* why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    return true;
  }
  if (!fs::is_directory(dir, ec)) {
    *why = dir + " is not a directory";
    return false;
  }
  std::vector<fs::path> logs;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !coder::replay::ReplayBuffer::isLogFile(name)) {
      *why = dir + " holds " + name + ", which is not a replay log: pick an empty or new --dir";
      return false;
    }
    logs.push_back(entry.path());
  }
  if (ec) {
    *why = dir + ": " + ec.message();
    return false;
  }
  for (const auto& log : logs) {
    fs::remove(log, ec);
  }
  fs::remove(dir, ec);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t capacity = 100000;
  std::string dir = "/tmp/coder_bench_replay";
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_bench_replay", "usage: coder_bench_replay [--capacity 100000] [--dir D]\n",
      [&](coder::core::CommandLine& cl) {
        if (cl.option() == "--capacity") {
          capacity = static_cast<std::size_t>(cl.integerIn(1000, 10000000));
        } else if (cl.option() == "--dir") {
          dir = cl.value();
        } else {
          cl.unknown();
        }
      });
  if (status) {
    return *status;
  }
  std::string why;
  if (!clearReplayDirectory(dir, &why)) {
    std::fprintf(stderr, "coder_bench_replay: %s\n", why.c_str());
    return 2;
  }
  try {
    coder::core::tuneMalloc();
    coder::replay::ReplayOptions options;
    options.directory = dir;
    options.capacity = capacity;
    const double rss_before = residentBytes();
    coder::replay::ReplayBuffer buffer(options);
    Source source(options.height);

    const int singles = 500;
    auto t = Clock::now();
    for (int i = 0; i < singles; ++i) {
      buffer.insert(std::vector<coder::core::Transition>{source.next()});
    }
    std::printf("durable inserts, one per call: %.0f /s\n", singles / since(t));

    std::size_t inserted = singles;
    double batch_time = 0.0;
    std::size_t batched = 0;
    while (inserted < capacity) {
      std::vector<coder::core::Transition> batch;
      for (int i = 0; i < 50; ++i) {
        batch.push_back(source.next());
      }
      const std::size_t n = batch.size();
      t = Clock::now();
      buffer.insert(std::move(batch));  // as the replay_buffer node does with a request
      batch_time += since(t);
      batched += n;
      inserted += n;
    }
    std::printf("durable inserts, batches of 50: %.0f /s (%zu transitions)\n", batched / batch_time,
                batched);
    const double rss = residentBytes() - rss_before;
    const double raw = static_cast<double>(6 * options.height * options.width);
    std::printf(
        "memory: %.0f bytes per transition (one raw two-camera frame is %.0f bytes; "
        "%llu distinct frames for %llu transitions)\n",
        rss / static_cast<double>(buffer.size()), raw,
        static_cast<unsigned long long>(buffer.distinctFrames()),
        static_cast<unsigned long long>(buffer.size()));

    std::mt19937_64 rng(3);
    std::vector<double> times;
    for (int i = 0; i < 200; ++i) {
      t = Clock::now();
      const auto b = buffer.sample(128, 0.0, &rng);
      times.push_back(since(t) * 1e3);
      if (b.size != 128) {
        return 1;
      }
    }
    std::sort(times.begin(), times.end());
    std::printf("sample of 128 from %llu: p50 %.2f ms, p99 %.2f ms\n",
                static_cast<unsigned long long>(buffer.size()), times[100], times[198]);
    std::printf("disk: %.1f GB\n", buffer.counts().disk_bytes / 1e9);
    if (!clearReplayDirectory(dir, &why)) {
      std::fprintf(stderr, "coder_bench_replay: %s\n", why.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_bench_replay: %s\n", e.what());
    return 1;
  }
  return 0;
}
