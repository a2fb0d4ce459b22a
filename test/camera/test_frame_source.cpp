#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "coder/camera/camera_config.h"
#include "coder/camera/frame_source.h"
#include "coder/core/error.h"

namespace coder {
namespace camera {
namespace {

std::string tempPath(const std::string& name) {
  return "/tmp/coder_test_camera_" + std::to_string(::getpid()) + "_" + name;
}

// A 320x240 video whose left half is red and right half blue (BGR on disk).
void writeVideo(const std::string& path, int frames) {
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(320, 240));
  ASSERT_TRUE(w.isOpened()) << "cannot write " << path;
  for (int i = 0; i < frames; ++i) {
    cv::Mat f(240, 320, CV_8UC3, cv::Scalar(255, 0, 0));
    f(cv::Rect(0, 0, 160, 240)).setTo(cv::Scalar(0, 0, 255));
    w.write(f);
  }
}

CameraConfig fileCamera(const std::string& path) {
  CameraConfig c;
  c.name = "camera_test";
  c.device = path;
  c.reconnect_period = 0.05;
  return c;
}

const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgb, int side, int x, int y) {
  return rgb.data() + 3 * (y * side + x);
}

TEST(FrameSource, CentredSquareCropIsResizedToRgb) {
  const std::string path = tempPath("halves.avi");
  writeVideo(path, 3);
  FrameSource source(fileCamera(path));
  std::vector<std::uint8_t> rgb;
  ASSERT_EQ(source.read(&rgb), ReadResult::kFrame) << source.lastMessage();
  ASSERT_EQ(rgb.size(), 100U * 100U * 3U);
  const std::uint8_t* left = pixel(rgb, 100, 10, 50);
  const std::uint8_t* right = pixel(rgb, 100, 90, 50);
  EXPECT_GT(left[0], 200);  // red in RGB order
  EXPECT_LT(left[2], 60);
  EXPECT_GT(right[2], 200);  // blue
  EXPECT_LT(right[0], 60);
  std::remove(path.c_str());
}

TEST(FrameSource, ExplicitCropKeepsOnlyItsRegion) {
  const std::string path = tempPath("crop.avi");
  writeVideo(path, 2);
  CameraConfig c = fileCamera(path);
  c.crop = {0, 0, 150, 240};
  c.image_size = 50;
  FrameSource source(c);
  std::vector<std::uint8_t> rgb;
  ASSERT_EQ(source.read(&rgb), ReadResult::kFrame);
  ASSERT_EQ(rgb.size(), 50U * 50U * 3U);
  EXPECT_GT(pixel(rgb, 50, 45, 25)[0], 200);  // still red at the right edge

  c.crop = {200, 0, 200, 240};
  FrameSource outside(c);
  try {
    outside.read(&rgb);
    FAIL() << "a crop outside the frame was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(FrameSource, FilesLoopOrEndAsConfigured) {
  const std::string path = tempPath("short.avi");
  writeVideo(path, 2);
  std::vector<std::uint8_t> rgb;
  FrameSource looping(fileCamera(path));
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(looping.read(&rgb), ReadResult::kFrame) << "read " << i;
  }
  CameraConfig once = fileCamera(path);
  once.loop = false;
  FrameSource single(once);
  EXPECT_EQ(single.read(&rgb), ReadResult::kFrame);
  EXPECT_EQ(single.read(&rgb), ReadResult::kFrame);
  EXPECT_EQ(single.read(&rgb), ReadResult::kEnded);
  EXPECT_NE(single.lastMessage().find("ended"), std::string::npos);
  std::remove(path.c_str());
}

TEST(FrameSource, MissingDeviceIsRetriedAndPickedUpWhenItAppears) {
  const std::string path = tempPath("later.avi");
  std::remove(path.c_str());
  FrameSource source(fileCamera(path));
  std::vector<std::uint8_t> rgb;
  EXPECT_EQ(source.read(&rgb), ReadResult::kReconnecting);
  EXPECT_NE(source.lastMessage().find("cannot open " + path), std::string::npos)
      << source.lastMessage();
  writeVideo(path, 2);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  ReadResult r = ReadResult::kReconnecting;
  while (r != ReadResult::kFrame && std::chrono::steady_clock::now() < deadline) {
    r = source.read(&rgb);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(r, ReadResult::kFrame);
  EXPECT_NE(source.lastMessage().find("opened"), std::string::npos);

  // The device disappears: the source says so and keeps trying.
  std::remove(path.c_str());
  for (int i = 0; i < 5 && r == ReadResult::kFrame; ++i) {
    r = source.read(&rgb);
  }
  EXPECT_EQ(r, ReadResult::kReconnecting);
  EXPECT_NE(source.lastMessage().find("lost"), std::string::npos) << source.lastMessage();
}

TEST(CameraConfig, LoadsEveryCameraAndNamesTheMissingOne) {
  const std::string path = tempPath("cameras.yaml");
  std::ofstream(path)
      << "cameras:\n"
         "  camera_shoulder: {device: /dev/video0, crop: [280, 0, 720, 720], rate: 15}\n"
         "  camera_gripper: {device: '2', frame_id: grip}\n";
  const auto all = CameraConfig::loadAll(path);
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].name, "camera_shoulder");
  EXPECT_EQ(all[0].frame_id, "camera_shoulder_optical_frame");
  EXPECT_EQ(all[0].crop[2], 720);
  EXPECT_DOUBLE_EQ(all[0].rate, 15.0);
  EXPECT_EQ(CameraConfig::load(path, "camera_gripper").frame_id, "grip");
  try {
    CameraConfig::load(path, "camera_wrist");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_shoulder, camera_gripper"), std::string::npos)
        << e.what();
  }
  std::ofstream(path)
      << "cameras:\n  camera_shoulder: {device: /dev/video0, crops: [0, 0, 1, 1]}\n";
  EXPECT_THROW(CameraConfig::loadAll(path), ConfigError);
  std::ofstream(path)
      << "cameras:\n  camera_shoulder: {device: /dev/video0, crop: [0, 0, 10, 0]}\n";
  EXPECT_THROW(CameraConfig::loadAll(path), ConfigError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace camera
}  // namespace coder
