#include "coder/xarm/report_stream.h"

#include <algorithm>

#include "coder/xarm/socket.h"

namespace coder {
namespace xarm {

ReportStream::ReportStream(std::string host, int port, Log log)
    : host_(std::move(host)), port_(port), log_(std::move(log)) {}

ReportStream::~ReportStream() { stop(); }

void ReportStream::start() {
  if (running_.exchange(true)) {
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void ReportStream::stop() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

bool ReportStream::latest(RealtimeReport* out, Clock::time_point* received) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_) {
    return false;
  }
  *out = latest_;
  if (received != nullptr) {
    *received = received_;
  }
  return true;
}

std::chrono::milliseconds ReportStream::age() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_) {
    return std::chrono::hours(24);
  }
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - received_);
}

void ReportStream::run() {
  const auto initial = std::chrono::milliseconds(50);
  auto wait = initial;
  while (running_) {
    try {
      Socket s = Socket::connect(host_, port_, std::chrono::milliseconds(500));
      ReportParser parser;
      std::uint8_t chunk[4096];
      wait = initial;
      while (running_) {
        const std::size_t n = s.receiveSome(chunk, sizeof(chunk), std::chrono::milliseconds(20));
        parser.feed(chunk, n);
        RealtimeReport r;
        while (parser.next(&r)) {
          std::lock_guard<std::mutex> lock(mutex_);
          latest_ = r;
          received_ = Clock::now();
          have_ = true;
          ++frames_;
        }
      }
    } catch (const ProtocolError& e) {
      ++malformed_;
      if (log_) {
        log_(std::string(e.what()) + "; reconnecting the report stream");
      }
    } catch (const ConnectionError& e) {
      if (log_ && wait == initial) {
        log_(std::string(e.what()) + " (report stream); retrying");
      }
    }
    // Back off in small slices so that stop() returns quickly.
    const auto until = Clock::now() + wait;
    while (running_ && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    wait = std::min(std::chrono::milliseconds(250), wait * 2);
  }
}

}  // namespace xarm
}  // namespace coder
