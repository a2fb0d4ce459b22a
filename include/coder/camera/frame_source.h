#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coder/camera/camera_config.h"

namespace cv {  // NOLINT(readability-identifier-naming): OpenCV's namespace
class VideoCapture;
}

namespace coder {
namespace camera {

/// What one read gave.
enum class ReadResult {
  kFrame,         ///< `rgb` holds a new image
  kReconnecting,  ///< the device is gone; a reopen is attempted every reconnect_period
  kEnded,         ///< a video file ended and loop is off
};

/// Frames from a V4L2 device, a video file or a URL through OpenCV, cropped
/// and resized to image_size x image_size RGB (rgb8, row-major, 3 bytes per
/// pixel). A device that disappears is reopened every reconnect_period; the
/// transitions are reported through lastMessage().
class FrameSource {
 public:
  explicit FrameSource(CameraConfig config);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  /// Reads the next frame into `rgb` (resized to image_size^2 * 3 bytes).
  /// Never throws for a missing or lost device: it returns kReconnecting.
  /// @throws InvalidInput when the crop region lies outside the frame.
  ReadResult read(std::vector<std::uint8_t>* rgb);

  bool isOpen() const;
  /// The newest state change ("opened ...", "lost ...", "cannot open ...").
  const std::string& lastMessage() const { return message_; }
  /// Increments whenever lastMessage() changes.
  int messageCount() const { return messages_; }
  const CameraConfig& config() const { return config_; }

 private:
  bool tryOpen();
  void say(const std::string& text);
  CameraConfig config_;
  std::unique_ptr<cv::VideoCapture> capture_;
  double next_attempt_ = 0.0;  // [s] monotonic time of the next reopen
  bool is_file_ = false;
  std::string message_;
  int messages_ = 0;
};

}  // namespace camera
}  // namespace coder
