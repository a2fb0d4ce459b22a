#include "coder/camera/frame_source.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>

#include "coder/core/error.h"

namespace coder {
namespace camera {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.size() < 4 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

FrameSource::FrameSource(CameraConfig config) : config_(std::move(config)) {
  is_file_ = config_.device.rfind("/dev/", 0) != 0 && !isIndex(config_.device) &&
             config_.device.find("://") == std::string::npos;
}

FrameSource::~FrameSource() = default;

bool FrameSource::isOpen() const { return capture_ && capture_->isOpened(); }

void FrameSource::say(const std::string& text) {
  if (text != message_) {
    message_ = text;
    ++messages_;
  }
}

bool FrameSource::tryOpen() {
  capture_ = std::make_unique<cv::VideoCapture>();
  const std::string& d = config_.device;
  bool ok = false;
  if (is_file_ && !std::ifstream(d).good()) {
    ok = false;
  } else if (isIndex(d)) {
    ok = capture_->open(std::atoi(d.c_str()), cv::CAP_V4L2);
  } else if (d.rfind("/dev/", 0) == 0) {
    ok = capture_->open(d, cv::CAP_V4L2);
  } else {
    ok = capture_->open(d);
  }
  if (!ok || !capture_->isOpened()) {
    capture_.reset();
    say("camera " + config_.name + ": cannot open " + d + "; retrying every " +
        std::to_string(config_.reconnect_period) + " s");
    next_attempt_ = now() + config_.reconnect_period;
    return false;
  }
  if (config_.capture_width > 0) {
    capture_->set(cv::CAP_PROP_FRAME_WIDTH, config_.capture_width);
  }
  if (config_.capture_height > 0) {
    capture_->set(cv::CAP_PROP_FRAME_HEIGHT, config_.capture_height);
  }
  say("camera " + config_.name + ": opened " + d);
  return true;
}

ReadResult FrameSource::read(std::vector<std::uint8_t>* rgb) {
  if (!isOpen()) {
    if (now() < next_attempt_ || !tryOpen()) {
      return ReadResult::kReconnecting;
    }
  }
  cv::Mat frame;
  bool got = capture_->read(frame) && !frame.empty();
  const bool file_present = is_file_ && std::ifstream(config_.device).good();
  if (!got && file_present && config_.loop) {
    capture_->set(cv::CAP_PROP_POS_FRAMES, 0);
    got = capture_->read(frame) && !frame.empty();
  }
  if (!got) {
    capture_.reset();
    if (file_present && !config_.loop) {
      say("camera " + config_.name + ": " + config_.device + " ended");
      return ReadResult::kEnded;
    }
    say("camera " + config_.name + ": lost " + config_.device + "; reopening every " +
        std::to_string(config_.reconnect_period) + " s");
    next_attempt_ = now() + config_.reconnect_period;
    return ReadResult::kReconnecting;
  }
  cv::Rect roi;
  if (config_.crop[2] == 0) {
    const int side = std::min(frame.cols, frame.rows);
    roi = cv::Rect((frame.cols - side) / 2, (frame.rows - side) / 2, side, side);
  } else {
    roi = cv::Rect(config_.crop[0], config_.crop[1], config_.crop[2], config_.crop[3]);
    if (roi.x + roi.width > frame.cols || roi.y + roi.height > frame.rows) {
      throw InvalidInput("camera " + config_.name + ": crop [" + std::to_string(roi.x) + ", " +
                         std::to_string(roi.y) + ", " + std::to_string(roi.width) + ", " +
                         std::to_string(roi.height) + "] lies outside the " +
                         std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                         " frame of " + config_.device);
    }
  }
  cv::Mat small;
  // INTER_AREA averages the pixels each output pixel covers: no aliasing.
  cv::resize(frame(roi), small, cv::Size(config_.image_size, config_.image_size), 0, 0,
             cv::INTER_AREA);
  cv::Mat out(config_.image_size, config_.image_size, CV_8UC3);
  if (small.channels() == 1) {
    cv::cvtColor(small, out, cv::COLOR_GRAY2RGB);
  } else {
    cv::cvtColor(small, out, cv::COLOR_BGR2RGB);
  }
  rgb->assign(out.data, out.data + out.total() * 3);
  return ReadResult::kFrame;
}

}  // namespace camera
}  // namespace coder
