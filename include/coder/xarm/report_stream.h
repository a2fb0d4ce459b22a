#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "coder/xarm/realtime_report.h"

namespace coder {
namespace xarm {

/// Reads the 100 Hz real-time report stream (port 30003) on its own thread,
/// keeps the newest frame, and reconnects with backoff when the stream drops
/// or sends a malformed frame (logged, never fatal).
class ReportStream {
 public:
  using Clock = std::chrono::steady_clock;
  using Log = std::function<void(const std::string&)>;

  ReportStream(std::string host, int port, Log log = nullptr);
  ~ReportStream();
  ReportStream(const ReportStream&) = delete;
  ReportStream& operator=(const ReportStream&) = delete;

  void start();
  void stop();

  /// Newest frame and when it arrived. @return false before the first frame.
  bool latest(RealtimeReport* out, Clock::time_point* received) const;
  /// Time since the newest frame; a very large value before the first one.
  std::chrono::milliseconds age() const;
  std::uint64_t frames() const { return frames_.load(); }
  std::uint64_t malformed() const { return malformed_.load(); }

 private:
  void run();
  std::string host_;
  int port_;
  Log log_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  RealtimeReport latest_;
  Clock::time_point received_{};
  bool have_ = false;
  std::atomic<std::uint64_t> frames_{0}, malformed_{0};
};

}  // namespace xarm
}  // namespace coder
